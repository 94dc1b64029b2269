build-san/obj/pc_elman.o: src/pc_elman.c src/pc_elman.h src/pc_rng.h \
 src/pc_err.h src/pc_lapack.h src/pc_nn.h
src/pc_elman.h:
src/pc_rng.h:
src/pc_err.h:
src/pc_lapack.h:
src/pc_nn.h:
