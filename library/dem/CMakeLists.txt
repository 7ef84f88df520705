# dem: the soft-sphere DEM engine: particle store (structure of arrays), contact models
# composed from sub-models, walls, linked-cell neighbour search, velocity-Verlet
# integration, insertion, and the analytic Hertz impact used to verify it.
add_library(xdem_dem STATIC
  particle_store.cpp
  contact_history.cpp
  material.cpp
  contact_model.cpp
  contact_submodels.cpp
  input_schema.cpp
  walls.cpp
  drum.cpp
  neighbour_search.cpp
  system.cpp
  integration.cpp
  contact_graph.cpp
  system_rebuild.cpp
  contact_forces.cpp
  diagnostics.cpp
  system_checkpoint.cpp
  hertz_theory.cpp
  insertion.cpp
  analysis.cpp
  thermal.cpp
  contact_batch.cpp)
target_include_directories(xdem_dem PUBLIC ${PROJECT_SOURCE_DIR}/library)
# Checkpoints go through core/state_archive.hpp: the engine never links io (HDF5, VTK).
target_link_libraries(xdem_dem PUBLIC xdem_core OpenMP::OpenMP_CXX PRIVATE xdem_warnings)
# The kernels never read errno nor floating-point exception flags: without errno std::sqrt
# is one instruction (no test and branch to the library call), and without trapping math
# the batch kernel's selects may evaluate both sides, so it vectorises (contact_batch.hpp).
# Neither option changes a result: no reassociation, IEEE arithmetic as before. No
# contraction into fused multiply-adds either, so that the AVX2/AVX-512 clones of the batch
# kernel give the same bits as the baseline one and runs agree across machines.
target_compile_options(xdem_dem PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
