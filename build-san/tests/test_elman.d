build-san/tests/test_elman: tests/test_elman.c src/pc_elman.h \
 src/pc_rng.h src/pc_err.h src/pc_lm.h src/pc_gn.h src/pc_rng.h \
 tests/pc_test.h
src/pc_elman.h:
src/pc_rng.h:
src/pc_err.h:
src/pc_lm.h:
src/pc_gn.h:
src/pc_rng.h:
tests/pc_test.h:
