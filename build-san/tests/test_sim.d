build-san/tests/test_sim: tests/test_sim.c src/pc_data.h src/pc_rng.h \
 src/pc_err.h src/pc_io.h src/pc_rng.h src/pc_sim.h tests/pc_test.h
src/pc_data.h:
src/pc_rng.h:
src/pc_err.h:
src/pc_io.h:
src/pc_rng.h:
src/pc_sim.h:
tests/pc_test.h:
