build-san/obj/pc_sim.o: src/pc_sim.c src/pc_sim.h src/pc_err.h
src/pc_sim.h:
src/pc_err.h:
