build-san/obj/pc_fit.o: src/pc_fit.c src/pc_fit.h src/pc_elman.h \
 src/pc_rng.h src/pc_lm.h src/pc_gn.h src/pc_nn.h src/pc_sgdreg.h \
 src/pc_tdl.h src/pc_err.h src/pc_lapack.h
src/pc_fit.h:
src/pc_elman.h:
src/pc_rng.h:
src/pc_lm.h:
src/pc_gn.h:
src/pc_nn.h:
src/pc_sgdreg.h:
src/pc_tdl.h:
src/pc_err.h:
src/pc_lapack.h:
