xdem_add_test(test_dem
  SOURCES test_chung_ooi.cpp test_drum.cpp test_contact_kernel.cpp test_contact_submodels.cpp test_neighbour.cpp test_contact_graph.cpp test_system.cpp test_thermal.cpp test_radiation.cpp test_wall_surface.cpp test_porosity_profile.cpp
  LIBS xdem_dem xdem_io)
# particles/bed end to end through the xdem program.
xdem_add_test(test_particles_bed SOURCES test_particles_bed.cpp LIBS xdem_io VTK::CommonCore VTK::CommonDataModel VTK::IOXML LABEL cli)
vtk_module_autoinit(TARGETS test_particles_bed MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_dependencies(test_particles_bed xdem)
target_compile_definitions(test_particles_bed PRIVATE XDEM_BINARY="$<TARGET_FILE:xdem>")
# particles/bed with a rotary drum wall: feed, discharge, residence times, restart, bad input.
xdem_add_test(test_rotary_drum_bed SOURCES test_rotary_drum_bed.cpp LIBS xdem_io LABEL cli)
add_dependencies(test_rotary_drum_bed xdem)
target_compile_definitions(test_rotary_drum_bed PRIVATE XDEM_BINARY="$<TARGET_FILE:xdem>")
