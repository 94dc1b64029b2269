build-san/obj/pc_narx.o: src/pc_narx.c src/pc_narx.h src/pc_nn.h \
 src/pc_rng.h src/pc_tdl.h src/pc_err.h
src/pc_narx.h:
src/pc_nn.h:
src/pc_rng.h:
src/pc_tdl.h:
src/pc_err.h:
