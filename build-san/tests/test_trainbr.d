build-san/tests/test_trainbr: tests/test_trainbr.c src/pc_err.h \
 src/pc_nn.h src/pc_rng.h src/pc_rng.h tests/pc_test.h src/pc_trainbr.h \
 src/pc_lm.h src/pc_gn.h
src/pc_err.h:
src/pc_nn.h:
src/pc_rng.h:
src/pc_rng.h:
tests/pc_test.h:
src/pc_trainbr.h:
src/pc_lm.h:
src/pc_gn.h:
