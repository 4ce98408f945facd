// Closed rock surfaces as text files other tools read (cli.md `build`):
// - Wavefront OBJ: one object and group ("o NAME", "g NAME") per rock,
//   vertices numbered across the file, triangles as "f a b c", each rock's
//   colour as its material ("usemtl NAME") from the MTL file beside it
//   ("mtllib FILE"; formatObjMaterials: "newmtl NAME" with "Kd r g b");
// - GOCAD TSurf: one `GOCAD TSurf 1` object per rock (HEADER with name and
//   solid colour, a coordinate system with Z up in the map's units, TFACE
//   with VRTX and TRGL records), as Petrel, SKUA-GOCAD and GemPy users load;
// - GOCAD TSolid (`build --volume` to .ts): after the TSurf objects, one
//   `GOCAD TSolid 1` object per rock with the same header, TVOLUME with
//   VRTX and TETRA records (positively oriented in a right-handed frame,
//   Z up: ZPOSITIVE Elevation), as SKUA-GOCAD and LaGriT read.
// Numbers are written with 17 significant digits (round-trip exact).
#pragma once

#include "MarchingTetrahedra.h"
#include "RockVolumes.h"
#include "RockColors.h"

#include <string>
#include <vector>

namespace geosketch
{
struct NamedSurface
{
  std::string name;
  Rgb color{ 0.7, 0.7, 0.7 };
  const TriangleMesh* mesh = nullptr;
};

struct NamedSolid
{
  std::string name;
  Rgb color{ 0.7, 0.7, 0.7 };
  const TetrahedralMesh* mesh = nullptr;
};

/// The OBJ text; with `mtlFile` (a name relative to the OBJ's folder) each
/// rock uses the material of its name from it.
std::string formatObj(const std::vector<NamedSurface>& surfaces, const std::string& mtlFile = "");
/// The MTL text of the rocks' colours: one material per rock, named as its object.
std::string formatObjMaterials(const std::vector<NamedSurface>& surfaces);
/// The surfaces as TSurf objects, then the solids (if any) as TSolid objects.
std::string formatGocad(const std::vector<NamedSurface>& surfaces, const std::vector<NamedSolid>& solids = {});
}
