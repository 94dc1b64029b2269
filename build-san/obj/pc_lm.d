build-san/obj/pc_lm.o: src/pc_lm.c src/pc_lm.h src/pc_gn.h src/pc_err.h
src/pc_lm.h:
src/pc_gn.h:
src/pc_err.h:
