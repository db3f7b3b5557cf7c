// Header mutations of mesh files, for the reading-cost test and the fuzz seeds: every format
// the tool reads (OFF with its variants and OFF BINARY, OBJ, PLY ascii and binary, STL ascii
// and binary) written from one triangle soup, then with a wrong magic word, counts off by one
// or by 10^9, negative or missing counts, and ASCII/binary confusion.
#ifndef SMSP_TEST_FILE_MUTATIONS_H
#define SMSP_TEST_FILE_MUTATIONS_H

#include <array>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace smsp_test {

struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

struct Mutated_file
{
  std::string name;       // what was changed, for the test's messages
  std::string extension;  // ".off", ".obj", ".ply" or ".stl"
  std::string bytes;
};

inline void put_be32(std::string& s, std::uint32_t v)
{
  for(int k = 3; k >= 0; --k) s.push_back(char((v >> (8 * k)) & 0xff));
}
inline void put_le32(std::string& s, std::uint32_t v)
{
  for(int k = 0; k < 4; ++k) s.push_back(char((v >> (8 * k)) & 0xff));
}
inline std::uint32_t float_bits(double d)
{
  const float f = float(d);
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// ASCII OFF with the given first line and counts line; `extra` per-vertex values follow the
// coordinates (colours for COFF, normals for NOFF, texture coordinates for STOFF), `fourth`
// writes a homogeneous coordinate (4OFF).
inline std::string off_ascii(const Soup& s, const std::string& magic, const std::string& counts, int extra = 0,
                             bool fourth = false)
{
  std::ostringstream o;
  o.precision(17);
  if(!magic.empty()) o << magic << "\n";
  o << counts << "\n";
  for(const auto& p : s.points)
  {
    o << p[0] << " " << p[1] << " " << p[2];
    if(fourth) o << " 1";
    for(int k = 0; k < extra; ++k) o << " 0.5";
    o << "\n";
  }
  for(const auto& t : s.triangles) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return o.str();
}

// Binary OFF (big-endian 32-bit integers and floats, faces without a colour count, as CGAL
// reads them) with the given counts and, for the first face, the given degree.
inline std::string off_binary(const Soup& s, std::int64_t nv, std::int64_t nf, std::uint32_t first_degree = 3)
{
  std::string b = "OFF BINARY\n";
  put_be32(b, std::uint32_t(nv));
  put_be32(b, std::uint32_t(nf));
  put_be32(b, 0);
  for(const auto& p : s.points)
    for(double c : p) put_be32(b, float_bits(c));
  for(std::size_t f = 0; f < s.triangles.size(); ++f)
  {
    put_be32(b, f == 0 ? first_degree : 3);
    for(std::size_t v : s.triangles[f]) put_be32(b, std::uint32_t(v));
  }
  return b;
}

inline std::string obj(const Soup& s, const std::string& first_face_index = "")
{
  std::ostringstream o;
  o.precision(17);
  for(const auto& p : s.points) o << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(std::size_t f = 0; f < s.triangles.size(); ++f)
  {
    const auto& t = s.triangles[f];
    o << "f " << (f == 0 && !first_face_index.empty() ? first_face_index : std::to_string(t[0] + 1)) << " "
      << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return o.str();
}

// PLY header with the given format line and element counts (as text, so that they can be
// malformed), and a body in ASCII or binary little endian; `list_size` is the type of a face's
// vertex count, `first_degree` the count written for the first face.
inline std::string ply(const Soup& s, const std::string& format, const std::string& nv, const std::string& nf,
                       bool binary_body, const std::string& list_size = "uchar", std::uint32_t first_degree = 3)
{
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\nelement vertex " << nv
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << nf << "\nproperty list "
    << list_size << " int vertex_indices\nend_header\n";
  std::string b = h.str();
  const std::size_t size_bytes = list_size == "uchar" ? 1 : 4;
  if(binary_body)
  {
    for(const auto& p : s.points)
      for(double c : p) put_le32(b, float_bits(c));
    for(std::size_t f = 0; f < s.triangles.size(); ++f)
    {
      const std::uint32_t d = f == 0 ? first_degree : 3;
      if(size_bytes == 1) b.push_back(char(d & 0xff)); else put_le32(b, d);
      for(std::size_t v : s.triangles[f]) put_le32(b, std::uint32_t(v));
    }
    return b;
  }
  std::ostringstream o;
  o.precision(9);
  for(const auto& p : s.points) o << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(std::size_t f = 0; f < s.triangles.size(); ++f)
  {
    const auto& t = s.triangles[f];
    o << (f == 0 ? first_degree : 3) << " " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  return b + o.str();
}

inline std::string stl_ascii(const Soup& s, const std::string& first_word = "solid")
{
  std::ostringstream o;
  o.precision(9);
  o << first_word << " mesh\n";
  for(const auto& t : s.triangles)
  {
    o << "facet normal 0 0 0\nouter loop\n";
    for(std::size_t v : t)
      o << "vertex " << s.points[v][0] << " " << s.points[v][1] << " " << s.points[v][2] << "\n";
    o << "endloop\nendfacet\n";
  }
  o << "endsolid mesh\n";
  return o.str();
}

// Binary STL: an 80-byte header starting with `header`, the facet count `n`, 50 bytes a facet.
inline std::string stl_binary(const Soup& s, std::uint32_t n, const std::string& header = "binary")
{
  std::string b = header;
  b.resize(80, ' ');
  put_le32(b, n);
  for(const auto& t : s.triangles)
  {
    for(int k = 0; k < 3; ++k) put_le32(b, 0);
    for(std::size_t v : t)
      for(double c : s.points[v]) put_le32(b, float_bits(c));
    b.push_back(0);
    b.push_back(0);
  }
  return b;
}

inline std::vector<Mutated_file> header_mutations(const Soup& s)
{
  std::vector<Mutated_file> out;
  const std::int64_t V = std::int64_t(s.points.size()), F = std::int64_t(s.triangles.size());
  const std::int64_t G = 1000000000;
  auto add = [&](const std::string& name, const std::string& ext, const std::string& bytes) {
    out.push_back({name, ext, bytes});
  };
  auto counts = [](std::int64_t v, std::int64_t f) { return std::to_string(v) + " " + std::to_string(f) + " 0"; };

  // OFF: every magic word, with its own body and with the plain body.
  const std::string plain = counts(V, F);
  add("OFF", ".off", off_ascii(s, "OFF", plain));
  add("COFF", ".off", off_ascii(s, "COFF", plain, 4));
  add("NOFF", ".off", off_ascii(s, "NOFF", plain, 3));
  add("STOFF", ".off", off_ascii(s, "STOFF", plain, 2));
  add("4OFF", ".off", off_ascii(s, "4OFF", plain, 0, true));
  add("nOFF", ".off", off_ascii(s, "nOFF", "3 " + plain));
  for(const char* m : {"COFF", "NOFF", "STOFF", "4OFF", "nOFF", "CNOFF", "off", "Off", "OF", "SKEL"})
    add(std::string(m) + " over a plain body", ".off", off_ascii(s, m, plain));
  add("no magic word", ".off", off_ascii(s, "", plain));
  add("OFF and counts on one line", ".off", off_ascii(s, "OFF " + plain, ""));
  const std::string whole = off_ascii(s, "OFF", plain);
  add("OFF ending in a comment", ".off", whole + "# no newline after this comment");
  add("OFF with a comment instead of counts", ".off", "OFF\n# counts");
  add("OFF after a symbol, 10^90 faces", ".off", off_ascii(s, "@OFF", "0 1" + std::string(90, '0') + " 0"));
  // OFF counts.
  const std::pair<const char*, std::pair<std::int64_t, std::int64_t>> count_cases[] = {
    {"V+1", {V + 1, F}}, {"V-1", {V - 1, F}}, {"F+1", {V, F + 1}}, {"F-1", {V, F - 1}},
    {"V+1e9", {V + G, F}}, {"F+1e9", {V, F + G}}, {"V=-1", {-1, F}}, {"F=-1", {V, -1}},
    {"V+2^32", {V + (std::int64_t(1) << 32), F}}, {"F=1e18", {V, G * G}}};
  for(const auto& c : count_cases)
  {
    add(std::string("OFF ") + c.first, ".off", off_ascii(s, "OFF", counts(c.second.first, c.second.second)));
    if(c.second.first < (std::int64_t(1) << 31) && c.second.second < (std::int64_t(1) << 31))
      add(std::string("OFF BINARY ") + c.first, ".off", off_binary(s, c.second.first, c.second.second));
  }
  // CGAL's OFF header reader doubles the edge count in an int.
  add("OFF edge count 2^30", ".off", off_ascii(s, "OFF", std::to_string(V) + " " + std::to_string(F) + " 1073741824"));
  std::string binary_edges = off_binary(s, V, F);
  binary_edges.replace(19, 4, std::string("\x40\0\0\0", 4));
  add("OFF edge count 2^30, BINARY", ".off", binary_edges);
  add("OFF missing counts", ".off", off_ascii(s, "OFF", ""));
  add("OFF only a vertex count", ".off", off_ascii(s, "OFF", std::to_string(V)));
  add("OFF counts not numbers", ".off", off_ascii(s, "OFF", "many faces 0"));
  std::string huge_face = off_ascii(s, "OFF", plain);
  huge_face.replace(huge_face.rfind("\n3 "), 3, "\n1000000000 ");
  add("OFF face degree 1e9", ".off", huge_face);
  // OFF ASCII/binary confusion.
  add("OFF BINARY", ".off", off_binary(s, V, F));
  add("OFF BINARY face degree 2^31-1", ".off", off_binary(s, V, F, 0x7fffffffu));
  add("OFF BINARY over an ASCII body", ".off", off_ascii(s, "OFF BINARY", plain));
  add("OFF over a binary body", ".off", "OFF\n" + off_binary(s, V, F).substr(11));
  add("OFF BINARY truncated to its header", ".off", off_binary(s, V, F).substr(0, 23));

  // OBJ: no counts; wrong indices and binary bytes.
  add("OBJ", ".obj", obj(s));
  add("OBJ index 1e9", ".obj", obj(s, "1000000000"));
  add("OBJ index -1e9", ".obj", obj(s, "-1000000000"));
  add("OBJ index 2^64", ".obj", obj(s, "18446744073709551617"));
  add("OBJ over a binary body", ".obj", off_binary(s, V, F));

  // PLY.
  const std::string v = std::to_string(V), f = std::to_string(F);
  add("PLY ascii", ".ply", ply(s, "ascii", v, f, false));
  add("PLY binary", ".ply", ply(s, "binary_little_endian", v, f, true));
  add("PLY binary big endian over a little-endian body", ".ply", ply(s, "binary_big_endian", v, f, true));
  add("PLY ascii over a binary body", ".ply", ply(s, "ascii", v, f, true));
  add("PLY binary over an ASCII body", ".ply", ply(s, "binary_little_endian", v, f, false));
  add("PLY format unknown", ".ply", ply(s, "text", v, f, false));
  std::string no_element = ply(s, "ascii", v, f, false), uchar_z = no_element, no_z = no_element,
              run_together = no_element;
  no_z.erase(no_z.find("property float z\n"), 17);
  add("PLY vertex coordinate z missing", ".ply", no_z);
  // A count past its type's range reads as the largest value, which CGAL's reader allocates.
  std::string past_uint = ply(s, "ascii", v, f, false, "uint", 4000000000u);
  add("PLY ascii face degree past 2^32", ".ply", past_uint.replace(past_uint.find("4000000000"), 10, "99999999999"));
  std::string no_end = ply(s, "binary_little_endian", v, f, true);
  add("PLY header without end_header", ".ply", no_end.erase(no_end.find("end_header\n"), 11));
  const std::size_t minus = run_together.find(" -", run_together.find("end_header"));
  if(minus != std::string::npos)  // "0.5 -0.25" as "0.5-0.25": two numbers for CGAL's reader
    add("PLY ascii with two coordinates run together", ".ply", run_together.erase(minus, 1));
  no_element.erase(no_element.find("element vertex"), no_element.find('\n', no_element.find("element vertex")) + 1
                                                      - no_element.find("element vertex"));
  add("PLY property before any element", ".ply", no_element);
  uchar_z.replace(uchar_z.find("property float z"), 16, "property uchar z");
  add("PLY vertex coordinate of type uchar", ".ply", uchar_z);
  // CGAL's reader takes the format from the second line only, and skips a property of a type it
  // does not know; a face count of 4e9 on the body then shows whether the check reads as it does.
  std::string second_format = ply(s, "binary_little_endian", v, f, true, "uint", 4000000000u);
  second_format.insert(second_format.find("element vertex"), "format ascii 1.0\n");
  add("PLY binary with a second format line, face degree 4e9", ".ply", second_format);
  std::string unknown_type = ply(s, "binary_little_endian", v, f, true, "uint", 4000000000u);
  unknown_type.insert(unknown_type.find("element face"), "property fixed16 w\n");
  add("PLY binary with a property of unknown type, face degree 4e9", ".ply", unknown_type);
  std::string unknown_valid = ply(s, "binary_little_endian", v, f, true);
  unknown_valid.insert(unknown_valid.find("element face"), "property fixed16 w\n");
  add("PLY binary with a property of unknown type", ".ply", unknown_valid);
  for(bool binary : {false, true})
  {
    const std::string fmt = binary ? "binary_little_endian" : "ascii", tag = binary ? "PLY binary " : "PLY ascii ";
    const std::pair<const char*, std::pair<std::string, std::string>> cases[] = {
      {"V+1", {std::to_string(V + 1), f}}, {"V-1", {std::to_string(V - 1), f}},
      {"F+1", {v, std::to_string(F + 1)}}, {"F-1", {v, std::to_string(F - 1)}},
      {"V+1e9", {std::to_string(V + G), f}}, {"F+1e9", {v, std::to_string(F + G)}},
      {"V=-1", {"-1", f}}, {"F=-1", {v, "-1"}}, {"V missing", {"", f}}, {"F missing", {v, ""}},
      {"V=2^64", {"18446744073709551617", f}}};
    for(const auto& c : cases) add(tag + c.first, ".ply", ply(s, fmt, c.second.first, c.second.second, binary));
    add(tag + "face degree 4e9", ".ply", ply(s, fmt, v, f, binary, "uint", 4000000000u));
    add(tag + "face degree 255", ".ply", ply(s, fmt, v, f, binary, "uchar", 255));
  }

  // STL.
  const std::uint32_t n = std::uint32_t(F);
  add("STL ascii", ".stl", stl_ascii(s));
  add("STL ascii without 'solid'", ".stl", stl_ascii(s, "facets"));
  add("STL binary", ".stl", stl_binary(s, n));
  add("STL binary with a 'solid' header", ".stl", stl_binary(s, n, "solid exported"));
  add("STL binary N+1", ".stl", stl_binary(s, n + 1));
  add("STL binary N-1", ".stl", stl_binary(s, n - 1));
  add("STL binary N+1e9", ".stl", stl_binary(s, n + std::uint32_t(G)));
  add("STL binary N=2^32-1", ".stl", stl_binary(s, 0xffffffffu));
  add("STL binary with a 'solid' header, N+1e9", ".stl", stl_binary(s, n + std::uint32_t(G), "solid exported"));
  add("STL binary truncated in its header", ".stl", stl_binary(s, n).substr(0, 40));
  return out;
}

} // namespace smsp_test

#endif
