#include "TexturedMeshFiles.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

namespace geosketch
{
namespace
{
std::string number(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}
}

std::string base64(const std::string& bytes)
{
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3)
  {
    const std::uint32_t v = (static_cast<std::uint8_t>(bytes[i]) << 16) |
      (static_cast<std::uint8_t>(bytes[i + 1]) << 8) | static_cast<std::uint8_t>(bytes[i + 2]);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += digits[(v >> 6) & 63];
    out += digits[v & 63];
  }
  if (i < bytes.size())
  {
    std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string formatTexturedObj(
  const std::vector<TexturedMesh>& meshes, const std::vector<TexturedMaterial>& materials, const std::string& mtlFile)
{
  std::string out = "# GeoSketch layer-cake model\nmtllib " + mtlFile + "\n";
  std::size_t base = 1;
  for (const TexturedMesh& m : meshes)
  {
    out += "o " + m.name + "\n";
    for (const Point3& p : m.points)
      out += "v " + number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + "\n";
    for (const Point2& t : m.uv)
      out += "vt " + number(t.x()) + " " + number(t.y()) + "\n";
    for (const Point3& n : m.normals)
      out += "vn " + number(n.x()) + " " + number(n.y()) + " " + number(n.z()) + "\n";
    if (m.material >= 0 && m.material < static_cast<int>(materials.size()))
      out += "usemtl " + materials[m.material].name + "\n";
    for (const auto& t : m.triangles)
    {
      out += "f";
      for (int v : t)
      {
        const std::string i = std::to_string(base + static_cast<std::size_t>(v));
        out += " " + i + "/" + i + "/" + i;
      }
      out += "\n";
    }
    base += m.points.size();
  }
  return out;
}

std::string formatMtl(const std::vector<TexturedMaterial>& materials)
{
  std::string out = "# GeoSketch layer-cake materials\n";
  for (const TexturedMaterial& m : materials)
  {
    out += "newmtl " + m.name + "\n";
    out += "Ka 0.2 0.2 0.2\n";
    out += "Kd " + number(m.color[0]) + " " + number(m.color[1]) + " " + number(m.color[2]) + "\n";
    out += "Ks 0 0 0\n";
    out += "d " + number(m.opacity) + "\n";
    out += "illum 1\n";
    if (!m.imageFile.empty())
      out += "map_Kd " + m.imageFile + "\n";
  }
  return out;
}

std::string formatGltf(const std::vector<TexturedMesh>& meshes, const std::vector<TexturedMaterial>& materials)
{
  using nlohmann::json;
  std::string buffer;
  auto append = [&](const void* data, std::size_t bytes) {
    const std::size_t offset = buffer.size();
    buffer.append(static_cast<const char*>(data), bytes);
    while (buffer.size() % 4)
      buffer.push_back('\0');
    return offset;
  };
  json views = json::array(), accessors = json::array(), gltfMeshes = json::array(), nodes = json::array();
  auto addView = [&](std::size_t offset, std::size_t length, int target) {
    views.push_back({ { "buffer", 0 }, { "byteOffset", offset }, { "byteLength", length }, { "target", target } });
    return views.size() - 1;
  };
  for (std::size_t k = 0; k < meshes.size(); ++k)
  {
    const TexturedMesh& m = meshes[k];
    std::vector<float> positions, normals, uv;
    float lo[3] = { std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
      std::numeric_limits<float>::max() };
    float hi[3] = { -lo[0], -lo[1], -lo[2] };
    for (std::size_t i = 0; i < m.points.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        const float v = static_cast<float>(m.points[i][a]);
        positions.push_back(v);
        lo[a] = std::min(lo[a], v);
        hi[a] = std::max(hi[a], v);
        normals.push_back(i < m.normals.size() ? static_cast<float>(m.normals[i][a]) : 0.f);
      }
      const Point2 t = i < m.uv.size() ? m.uv[i] : Point2::Zero();
      uv.push_back(static_cast<float>(t.x()));
      uv.push_back(static_cast<float>(1.0 - t.y()));
    }
    std::vector<std::uint32_t> indices;
    for (const auto& t : m.triangles)
      for (int v : t)
        indices.push_back(static_cast<std::uint32_t>(v));
    const std::size_t n = m.points.size();
    const auto pv = addView(append(positions.data(), positions.size() * 4), positions.size() * 4, 34962);
    const auto nv = addView(append(normals.data(), normals.size() * 4), normals.size() * 4, 34962);
    const auto tv = addView(append(uv.data(), uv.size() * 4), uv.size() * 4, 34962);
    const auto iv = addView(append(indices.data(), indices.size() * 4), indices.size() * 4, 34963);
    const std::size_t a0 = accessors.size();
    accessors.push_back({ { "bufferView", pv }, { "componentType", 5126 }, { "count", n }, { "type", "VEC3" },
      { "min", { lo[0], lo[1], lo[2] } }, { "max", { hi[0], hi[1], hi[2] } } });
    accessors.push_back({ { "bufferView", nv }, { "componentType", 5126 }, { "count", n }, { "type", "VEC3" } });
    accessors.push_back({ { "bufferView", tv }, { "componentType", 5126 }, { "count", n }, { "type", "VEC2" } });
    accessors.push_back(
      { { "bufferView", iv }, { "componentType", 5125 }, { "count", indices.size() }, { "type", "SCALAR" } });
    json primitive = { { "attributes", { { "POSITION", a0 }, { "NORMAL", a0 + 1 }, { "TEXCOORD_0", a0 + 2 } } },
      { "indices", a0 + 3 }, { "mode", 4 } };
    if (m.material >= 0 && m.material < static_cast<int>(materials.size()))
      primitive["material"] = m.material;
    gltfMeshes.push_back({ { "name", m.name }, { "primitives", json::array({ primitive }) } });
    nodes.push_back({ { "name", m.name }, { "mesh", k } });
  }
  json images = json::array(), textures = json::array(), gltfMaterials = json::array();
  for (const TexturedMaterial& m : materials)
  {
    json pbr = { { "metallicFactor", 0.0 }, { "roughnessFactor", 1.0 } };
    if (!m.png.empty())
    {
      images.push_back({ { "uri", "data:image/png;base64," + base64(m.png) } });
      textures.push_back({ { "sampler", 0 }, { "source", images.size() - 1 } });
      pbr["baseColorTexture"] = { { "index", textures.size() - 1 } };
      pbr["baseColorFactor"] = { 1.0, 1.0, 1.0, m.opacity };
    }
    else
      pbr["baseColorFactor"] = { m.color[0], m.color[1], m.color[2], m.opacity };
    json material = { { "name", m.name }, { "pbrMetallicRoughness", pbr } };
    if (m.opacity < 1.0)
      material["alphaMode"] = "BLEND";
    gltfMaterials.push_back(material);
  }
  json scene = json::array();
  for (std::size_t k = 0; k < nodes.size(); ++k)
    scene.push_back(k);
  json gltf = { { "asset", { { "version", "2.0" }, { "generator", "GeoSketch" } } }, { "scene", 0 },
    { "scenes", json::array({ { { "nodes", scene } } }) }, { "nodes", nodes }, { "meshes", gltfMeshes },
    { "accessors", accessors }, { "bufferViews", views },
    { "buffers",
      json::array({ { { "byteLength", buffer.size() },
        { "uri", "data:application/octet-stream;base64," + base64(buffer) } } }) },
    { "materials", gltfMaterials } };
  if (!images.empty())
  {
    gltf["images"] = images;
    gltf["textures"] = textures;
    gltf["samplers"] = json::array({ { { "magFilter", 9729 }, { "minFilter", 9987 }, { "wrapS", 10497 },
      { "wrapT", 10497 } } });
  }
  return gltf.dump(1);
}
}
