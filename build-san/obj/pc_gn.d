build-san/obj/pc_gn.o: src/pc_gn.c src/pc_gn.h src/pc_err.h \
 src/pc_lapack.h
src/pc_gn.h:
src/pc_err.h:
src/pc_lapack.h:
