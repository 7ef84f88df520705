# coupling: between particles and fluid cells: locating particles in cells, void fraction
# and the weights with which sources are deposited and surroundings interpolated (and, to
# come, the drag, heat and mass closures). Depends on fluid and core; never on a component.
add_library(xdem_coupling STATIC
  cell_locator.cpp
  void_fraction.cpp
  drag.cpp
  particle_fluid_exchange.cpp
  linearised_heat.cpp)
target_include_directories(xdem_coupling PUBLIC ${PROJECT_SOURCE_DIR}/library)
target_link_libraries(xdem_coupling PUBLIC xdem_fluid xdem_core PRIVATE xdem_warnings)
