build-san/obj/pc_data.o: src/pc_data.c src/pc_data.h src/pc_rng.h \
 src/pc_err.h
src/pc_data.h:
src/pc_rng.h:
src/pc_err.h:
