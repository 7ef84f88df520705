# flowsheet: loader and checks, ports and components, the multi-rate scheduler.
add_library(xdem_flowsheet component.cpp flowsheet.cpp resources.cpp simulation.cpp step_clock.cpp
  particle_surroundings.cpp surface_condition.cpp gas_composition.cpp)
target_include_directories(xdem_flowsheet PUBLIC ${PROJECT_SOURCE_DIR}/library)
target_link_libraries(xdem_flowsheet PUBLIC xdem_core xdem_thermo xdem_particle xdem_io PRIVATE OpenMP::OpenMP_CXX xdem_warnings)
