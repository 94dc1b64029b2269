build-san/tests/test_nn: tests/test_nn.c src/pc_err.h src/pc_lm.h \
 src/pc_gn.h src/pc_metrics.h src/pc_narx.h src/pc_nn.h src/pc_rng.h \
 src/pc_tdl.h src/pc_nn.h src/pc_rng.h src/pc_sgdreg.h src/pc_tdl.h \
 tests/pc_test.h
src/pc_err.h:
src/pc_lm.h:
src/pc_gn.h:
src/pc_metrics.h:
src/pc_narx.h:
src/pc_nn.h:
src/pc_rng.h:
src/pc_tdl.h:
src/pc_nn.h:
src/pc_rng.h:
src/pc_sgdreg.h:
src/pc_tdl.h:
tests/pc_test.h:
