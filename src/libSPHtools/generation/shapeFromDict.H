#pragma once
// Shapes selected by keyword, in the manner of OpenFOAM's run-time selection:
//
//   shape { type box;      min (0 0 0); max (1 2 0); }
//   shape { type sphere;   centre (0.5 0.5 0); radius 0.1; }   // circle in 2-D
//   shape { type cylinder; point1 (..); point2 (..); radius 0.1; }
//   shape { type polygon;  points ((0 0 0) (1 0 0) (0 1 0)); zMin 0; zMax 1; }
//   shape { type union;        shapes ( {type box; ...} {type sphere; ...} ); }
//   shape { type intersection; shapes ( ... ); }
//   shape { type subtraction;  base { type box; ... } subtract ( { ... } ); }
//
// An unknown type lists the valid ones; a bad value names file, line, keyword.
#include "Dictionary.H"
#include "geometry/Shape.H"

#include <string>
#include <vector>

namespace sph
{

ShapePtr shapeFromDict(const Dictionary& dict, int dimensions);

const std::vector<std::string>& shapeTypeNames();

} // namespace sph
