build-san/obj/pc_sgdreg.o: src/pc_sgdreg.c src/pc_sgdreg.h src/pc_nn.h \
 src/pc_rng.h src/pc_err.h
src/pc_sgdreg.h:
src/pc_nn.h:
src/pc_rng.h:
src/pc_err.h:
