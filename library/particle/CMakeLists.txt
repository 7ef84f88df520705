# particle: the 1D interior of every particle (radial grid, batched implicit heat
# conduction), the analytic conduction series used to verify it, and Nusselt correlations.
add_library(xdem_particle STATIC
  radial_grid.cpp heat_conduction.cpp analytic_conduction.cpp heat_transfer_correlations.cpp process.cpp
  interior_state.cpp solid_store.cpp interior_batch.cpp)
target_include_directories(xdem_particle PUBLIC ${PROJECT_SOURCE_DIR}/library)
target_link_libraries(xdem_particle PUBLIC xdem_core xdem_thermo Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX xdem_warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/pore_gas.cmake)
