build-san/obj/pc_protocol.o: src/pc_protocol.c src/pc_protocol.h \
 src/pc_data.h src/pc_rng.h src/pc_err.h src/pc_io.h src/pc_metrics.h \
 src/pc_table.h
src/pc_protocol.h:
src/pc_data.h:
src/pc_rng.h:
src/pc_err.h:
src/pc_io.h:
src/pc_metrics.h:
src/pc_table.h:
