build-san/obj/pc_blas.o: src/pc_blas.c src/pc_blas.h
src/pc_blas.h:
