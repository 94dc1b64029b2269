build-san/obj/pc_trainbr.o: src/pc_trainbr.c src/pc_trainbr.h src/pc_lm.h \
 src/pc_gn.h src/pc_err.h
src/pc_trainbr.h:
src/pc_lm.h:
src/pc_gn.h:
src/pc_err.h:
