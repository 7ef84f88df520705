# Components behind the typed ports: particles/bed with a stream (surroundings, sources)
# and a receiver of its particles (the force slot).
xdem_add_test(test_coupling SOURCES test_bed_ports.cpp
  LIBS xdem_particles_bed xdem_particles_single xdem_fluid_uniform_stream xdem_drying_thermal xdem_flowsheet xdem_io)
# library/coupling alone: locating points in cells, void fraction, deposition, interpolation, drag laws.
xdem_add_test(test_coupling_closures SOURCES test_void_fraction.cpp test_drag.cpp test_exchange.cpp LIBS xdem_coupling)
