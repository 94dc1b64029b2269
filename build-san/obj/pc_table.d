build-san/obj/pc_table.o: src/pc_table.c src/pc_table.h src/pc_err.h \
 src/pc_io.h
src/pc_table.h:
src/pc_err.h:
src/pc_io.h:
