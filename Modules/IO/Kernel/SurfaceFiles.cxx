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
}

std::string formatObj(const std::vector<NamedSurface>& surfaces)
{
  std::string out = "# GeoSketch rock solids: one object per rock\n";
  std::int64_t base = 1;
  for (const auto& s : surfaces)
  {
    out += "o " + token(s.name) + "\n";
    for (const auto& p : s.mesh->points)
      append(out, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    for (const auto& t : s.mesh->triangles)
      out += "f " + std::to_string(t[0] + base) + " " + std::to_string(t[1] + base) + " " +
        std::to_string(t[2] + base) + "\n";
    base += static_cast<std::int64_t>(s.mesh->points.size());
  }
  return out;
}

std::string formatTSurf(const std::vector<NamedSurface>& surfaces)
{
  std::string out;
  for (const auto& s : surfaces)
  {
    out += "GOCAD TSurf 1\nHEADER {\nname:" + token(s.name) + "\n";
    append(out, "*solid*color:%.6g %.6g %.6g 1\n", s.color[0], s.color[1], s.color[2]);
    out += "}\n"
           "GOCAD_ORIGINAL_COORDINATE_SYSTEM\nNAME Default\nAXIS_NAME \"X\" \"Y\" \"Z\"\n"
           "AXIS_UNIT \"m\" \"m\" \"m\"\nZPOSITIVE Elevation\nEND_ORIGINAL_COORDINATE_SYSTEM\n"
           "TFACE\n";
    std::int64_t k = 1;
    for (const auto& p : s.mesh->points)
    {
      out += "VRTX " + std::to_string(k++) + " ";
      append(out, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    }
    for (const auto& t : s.mesh->triangles)
      out += "TRGL " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    out += "END\n";
  }
  return out;
}
}
