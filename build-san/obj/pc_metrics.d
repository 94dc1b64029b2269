build-san/obj/pc_metrics.o: src/pc_metrics.c src/pc_metrics.h \
 src/pc_err.h
src/pc_metrics.h:
src/pc_err.h:
