// Textured triangle meshes as files other tools read (cli.md `section`):
// - Wavefront OBJ with its MTL: one object ("o NAME") per mesh, with
//   positions, texture coordinates (vt, OpenGL's v up) and normals, faces
//   "f v/vt/vn"; each material's colour (Kd), opacity (d) and pattern image
//   (map_Kd, a PNG file beside the OBJ);
// - glTF 2.0 (.gltf, JSON): one node and mesh per mesh, positions, normals
//   and TEXCOORD_0 (v flipped to glTF's top-left origin), one buffer and the
//   pattern images embedded as base64 data URIs, repeating samplers,
//   metallic-roughness materials (alpha blended where the opacity is under 1).
// Numbers are written with 9 significant digits (float precision).
#pragma once

#include "Geometry2.h"

#include <array>
#include <string>
#include <vector>

namespace geosketch
{
struct TexturedMesh
{
  std::string name;
  int material = 0;
  std::vector<Point3> points;
  std::vector<Point3> normals;
  std::vector<Point2> uv;
  std::vector<std::array<int, 3>> triangles;
};

struct TexturedMaterial
{
  std::string name;
  std::array<double, 3> color{ 0.7, 0.7, 0.7 };
  double opacity = 1.0;
  /// The pattern image: a file name beside the OBJ (for the MTL), and the
  /// PNG file's bytes (embedded in glTF); both empty for a plain colour.
  std::string imageFile;
  std::string png;
};

std::string formatTexturedObj(const std::vector<TexturedMesh>& meshes,
  const std::vector<TexturedMaterial>& materials, const std::string& mtlFile);
std::string formatMtl(const std::vector<TexturedMaterial>& materials);
std::string formatGltf(const std::vector<TexturedMesh>& meshes, const std::vector<TexturedMaterial>& materials);

/// RFC 4648 base64 of arbitrary bytes.
std::string base64(const std::string& bytes);
}
