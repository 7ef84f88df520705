# Reusable flowsheet units, one folder each: components/<kind>/<name>/.
add_subdirectory(cfd/porous_zone)
add_subdirectory(fluid/uniform_stream)
add_subdirectory(particles/single)
add_subdirectory(particles/bed)
add_subdirectory(reactors/packed_bed)
add_subdirectory(reactors/rotary_drum)
