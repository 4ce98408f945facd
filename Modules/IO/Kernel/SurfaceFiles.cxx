#include "SurfaceFiles.h"

#include <cstdio>

namespace geosketch
{
namespace
{
void append(std::string& out, const char* format, double a, double b, double c)
{
  char line[128];
  std::snprintf(line, sizeof line, format, a, b, c);
  out += line;
}

/// A name without characters that break the formats' lines and tokens.
std::string token(const std::string& name)
{
  std::string t;
  for (char c : name)
    t += (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '"') ? '_' : c;
  return t.empty() ? std::string("rock") : t;
}

/// "GOCAD <type> 1", the header with name and colour, and the coordinate
/// system (the map's metres, Z up).
void appendHeader(std::string& out, const char* type, const std::string& name, const Rgb& color)
{
  out += std::string("GOCAD ") + type + " 1\nHEADER {\nname:" + token(name) + "\n";
  append(out, "*solid*color:%.6g %.6g %.6g 1\n", color[0], color[1], color[2]);
  out += "}\n"
         "GOCAD_ORIGINAL_COORDINATE_SYSTEM\nNAME Default\nAXIS_NAME \"X\" \"Y\" \"Z\"\n"
         "AXIS_UNIT \"m\" \"m\" \"m\"\nZPOSITIVE Elevation\nEND_ORIGINAL_COORDINATE_SYSTEM\n";
}

/// VRTX records numbered from 1.
template <class Points>
void appendVertices(std::string& out, const Points& points)
{
  std::int64_t k = 1;
  for (const auto& p : points)
  {
    out += "VRTX " + std::to_string(k++) + " ";
    append(out, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  }
}
}

std::string formatObj(const std::vector<NamedSurface>& surfaces, const std::string& mtlFile)
{
  std::string out = "# GeoSketch rock solids: one object per rock\n";
  if (!mtlFile.empty())
    out += "mtllib " + mtlFile + "\n";
  std::int64_t base = 1;
  for (const auto& s : surfaces)
  {
    out += "o " + token(s.name) + "\ng " + token(s.name) + "\n";
    if (!mtlFile.empty())
      out += "usemtl " + token(s.name) + "\n";
    for (const auto& p : s.mesh->points)
      append(out, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    for (const auto& t : s.mesh->triangles)
      out += "f " + std::to_string(t[0] + base) + " " + std::to_string(t[1] + base) + " " +
        std::to_string(t[2] + base) + "\n";
    base += static_cast<std::int64_t>(s.mesh->points.size());
  }
  return out;
}

std::string formatObjMaterials(const std::vector<NamedSurface>& surfaces)
{
  std::string out = "# GeoSketch rock colours: one material per rock\n";
  for (const auto& s : surfaces)
  {
    out += "newmtl " + token(s.name) + "\n";
    append(out, "Ka %.6g %.6g %.6g\n", 0.2 * s.color[0], 0.2 * s.color[1], 0.2 * s.color[2]);
    append(out, "Kd %.6g %.6g %.6g\n", s.color[0], s.color[1], s.color[2]);
    out += "Ks 0 0 0\nd 1\nillum 1\n";
  }
  return out;
}

std::string formatGocad(const std::vector<NamedSurface>& surfaces, const std::vector<NamedSolid>& solids)
{
  std::string out;
  for (const auto& s : surfaces)
  {
    appendHeader(out, "TSurf", s.name, s.color);
    out += "TFACE\n";
    appendVertices(out, s.mesh->points);
    for (const auto& t : s.mesh->triangles)
      out += "TRGL " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    out += "END\n";
  }
  for (const auto& s : solids)
  {
    appendHeader(out, "TSolid", s.name, s.color);
    out += "TVOLUME\n";
    appendVertices(out, s.mesh->points);
    for (const auto& t : s.mesh->tetrahedra)
      out += "TETRA " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + " " +
        std::to_string(t[3] + 1) + "\n";
    out += "END\n";
  }
  return out;
}
}
