build-san/obj/pc_err.o: src/pc_err.c src/pc_err.h
src/pc_err.h:
