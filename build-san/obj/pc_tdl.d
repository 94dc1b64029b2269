build-san/obj/pc_tdl.o: src/pc_tdl.c src/pc_tdl.h src/pc_err.h
src/pc_tdl.h:
src/pc_err.h:
