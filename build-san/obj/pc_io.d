build-san/obj/pc_io.o: src/pc_io.c src/pc_io.h src/pc_blas.h src/pc_err.h
src/pc_io.h:
src/pc_blas.h:
src/pc_err.h:
