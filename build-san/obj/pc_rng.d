build-san/obj/pc_rng.o: src/pc_rng.c src/pc_rng.h
src/pc_rng.h:
