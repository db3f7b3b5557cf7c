// The software rasterizer of the programs that write PNG pictures (render_spheres, morph_meshes):
// flat-shaded triangles, 2x2 supersampled, written with libpng; not part of the package.
#ifndef SMSP_PNG_RENDER_H
#define SMSP_PNG_RENDER_H

#include <Eigen/Dense>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

struct Image
{
  int width, height;
  std::vector<float> rgb;  // row-major, 3 floats per pixel
  Image(int w, int h) : width(w), height(h), rgb(3 * std::size_t(w) * h, 1.f) {}
};

inline bool write_png(const std::string& file, const Image& im)
{
  FILE* out = std::fopen(file.c_str(), "wb");
  if(!out) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if(!info || setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    std::fclose(out);
    return false;
  }
  png_init_io(png, out);
  png_set_IHDR(png, info, im.width, im.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 9);
  png_write_info(png, info);
  std::vector<png_byte> row(3 * std::size_t(im.width));
  for(int y = 0; y < im.height; ++y)
  {
    for(int k = 0; k < 3 * im.width; ++k)
      row[k] = png_byte(std::lround(255 * std::clamp(im.rgb[3 * std::size_t(y) * im.width + k], 0.f, 1.f)));
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(out) == 0;
}

// What one panel shows: positions (camera space, unit-sized), normals, and a color per corner.
struct Scene
{
  std::vector<Eigen::Vector3d> position, normal;             // per vertex
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<std::array<Eigen::Vector3d, 3>> corner_color;  // per face
  // If not empty, per face: texture coordinates, shown as a checkerboard of squares of
  // `checker` (width, height) in uv, in place of the colors.
  std::vector<std::array<Eigen::Vector2d, 3>> corner_uv;
  Eigen::Vector2d checker;
};

// Rasterizes `scene` into the square panel at column `panel` of `image`, 2x2 supersampled.
inline void rasterize(const Scene& scene, Image& image, int panel, int size)
{
  const int s = 2 * size;
  std::vector<double> depth(std::size_t(s) * s, -HUGE_VAL);
  std::vector<Eigen::Vector3d> color(std::size_t(s) * s, Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, 0.5, 1).normalized();
  auto screen = [s](const Eigen::Vector3d& p) { return Eigen::Vector2d((0.92 * p.x() + 1) * s / 2, (1 - 0.92 * p.y()) * s / 2); };
  for(std::size_t f = 0; f < scene.faces.size(); ++f)
  {
    const auto& t = scene.faces[f];
    const Eigen::Vector2d a = screen(scene.position[t[0]]), b = screen(scene.position[t[1]]), c = screen(scene.position[t[2]]);
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if(std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()})))),
              x1 = std::min(s - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()})))),
              y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()})))),
              y1 = std::min(s - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for(int y = y0; y <= y1; ++y)
      for(int x = x0; x <= x1; ++x)
      {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        auto edge = [&p](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
          return (v - u).x() * (p - u).y() - (v - u).y() * (p - u).x();
        };
        const double l0 = edge(b, c) / area, l1 = edge(c, a) / area, l2 = edge(a, b) / area;
        if(l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * scene.position[t[0]].z() + l1 * scene.position[t[1]].z() + l2 * scene.position[t[2]].z();
        const std::size_t k = std::size_t(y) * s + x;
        if(z <= depth[k]) continue;
        depth[k] = z;
        const Eigen::Vector3d n = (l0 * scene.normal[t[0]] + l1 * scene.normal[t[1]] + l2 * scene.normal[t[2]]).normalized();
        Eigen::Vector3d albedo;
        if(scene.corner_uv.empty())
          albedo = l0 * scene.corner_color[f][0] + l1 * scene.corner_color[f][1] + l2 * scene.corner_color[f][2];
        else
        {
          const Eigen::Vector2d uv = l0 * scene.corner_uv[f][0] + l1 * scene.corner_uv[f][1] + l2 * scene.corner_uv[f][2];
          const long square = long(std::floor(uv.x() / scene.checker.x())) + long(std::floor(uv.y() / scene.checker.y()));
          albedo = square % 2 == 0 ? Eigen::Vector3d(0.95, 0.93, 0.88) : Eigen::Vector3d(0.20, 0.33, 0.55);
        }
        color[k] = albedo * (0.3 + 0.7 * std::abs(n.dot(light)));  // two-sided: inward meshes too
      }
  }
  for(int y = 0; y < size; ++y)
    for(int x = 0; x < size; ++x)
    {
      const Eigen::Vector3d c = 0.25 * (color[std::size_t(2 * y) * s + 2 * x] + color[std::size_t(2 * y) * s + 2 * x + 1]
                            + color[std::size_t(2 * y + 1) * s + 2 * x] + color[std::size_t(2 * y + 1) * s + 2 * x + 1]);
      for(int ch = 0; ch < 3; ++ch)
        image.rgb[3 * (std::size_t(y) * image.width + std::size_t(panel) * size + x) + ch] = float(c[ch]);
    }
}

#endif
