build-san/obj/pc_stats.o: src/pc_stats.c src/pc_stats.h src/pc_err.h
src/pc_stats.h:
src/pc_err.h:
