// The YAML of the DEM engine's inputs, declared once as schemas (core/schema.hpp) that
// both check the input and generate the reference (`xdem components particles/bed`), and
// the readers that turn the checked input into the engine's settings: the contact model
// composed of registered sub-models (contact_submodels.hpp), walls (walls.hpp), and
// insertion entries with their regions and size distributions (insertion.hpp). A
// component such as particles/bed nests these schemas in its own. A user writes
//
//   contact: {normal: hertz, tangential: history, rolling: epsd, rolling_damping: 0.3}
//   walls:
//     - {type: cylinder, point: [0, 0, 0], axis: [0, 1, 0], radius: 0.1 m, angular_velocity: [0, 2 rad/s, 0]}
//   insertion:
//     - {type: random, count: 500, region: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]},
//        diameter: {distribution: normal, mean: 3 mm, std: 0.3 mm, min: 2 mm, max: 4 mm}}
//
// Every defect is an InputError at its YAML line: an unknown sub-model, wall or insertion
// type lists the valid names, and a parameter of a sub-model that is not chosen (stiffness
// with hertz) names the sub-model it belongs to.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/schema.hpp"
#include "dem/contact_model.hpp"
#include "dem/insertion.hpp"

namespace xdem::dem {

// `contact:` with every selector and every sub-model's parameters (reference and first check).
std::shared_ptr<Schema> contact_schema();
// Reads `contact:` (an undefined node gives the defaults): the sub-models by name from
// their registries, then only the parameters the chosen ones declare.
ContactSettings parse_contact(const Config& node);

// `walls:` items: their types, and the keys of one type (shape, material, name, motion).
const std::vector<std::string>& wall_types();
std::shared_ptr<Schema> wall_schema(const std::string& type);

// `region:` of an insertion (box or cylinder) and its reader (located errors).
std::shared_ptr<Schema> region_schema();
Region parse_region(const Parameters& p);

// `diameter:` of an insertion: a quantity (3 mm) or a size distribution map.
std::shared_ptr<Schema> diameter_schema();
SizeDistribution parse_diameter(const Config& node);

// `insertion:` items: their types, and the keys of one type.
const std::vector<std::string>& insertion_types();
std::shared_ptr<Schema> insertion_schema(const std::string& type);

}  // namespace xdem::dem
