build-san/obj/pc_nn.o: src/pc_nn.c src/pc_nn.h src/pc_rng.h src/pc_err.h
src/pc_nn.h:
src/pc_rng.h:
src/pc_err.h:
