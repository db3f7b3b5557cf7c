// Every file is answered in time and memory proportional to its size: header mutations of the
// bundled meshes in every format (file_mutations.h) are read, each in a child process, and each
// answer must come within 2 s and 200 MB (peak resident set of the child, and every allocation
// through operator new), with a message. Files whose header promises more than the file holds
// must get ERROR_FILE_TOO_SHORT, also where a PLY header tempts the check to read the body
// otherwise than CGAL's reader does (a second format line, a property of unknown type). PLY
// headers that CGAL's reader misreads (a property before any element, a coordinate of an integer
// type or none, no end_header), and OFF edge counts that overflow its header reader, must get
// ERROR_MALFORMED_FILE. The unmutated files, and those with a comment at their end, must read.
#include "file_mutations.h"
#include "test_support.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <new>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

// Allocations through operator new are counted in the child; past the limit they fail, and
// the child reports that it tried.
static std::atomic<std::size_t> live_bytes(0);
static std::size_t allocation_limit = std::size_t(-1);
static std::atomic<bool> limit_hit(false);

void* operator new(std::size_t n)
{
  if(live_bytes + n > allocation_limit) { limit_hit = true; throw std::bad_alloc(); }
  void* p = std::malloc(n + 16);
  if(!p) throw std::bad_alloc();
  *static_cast<std::size_t*>(p) = n;
  live_bytes += n;
  return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept
{
  if(!p) return;
  char* base = static_cast<char*>(p) - 16;
  live_bytes -= *reinterpret_cast<std::size_t*>(base);
  std::free(base);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

const double max_seconds = 2;
const long max_kilobytes = 200 * 1000;

smsp_test::Soup read_soup(const std::string& file)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  CGAL::IO::read_polygon_soup(file, points, polygons);
  smsp_test::Soup s;
  for(const Point_3& p : points) s.points.push_back({p.x(), p.y(), p.z()});
  for(const auto& f : polygons) s.triangles.push_back({f[0], f[1], f[2]});
  return s;
}

struct Answer
{
  int status = -1;
  std::string message;
  double seconds = 0;
  long kilobytes = 0;
  bool tried_too_much = false;
  bool crashed = false;
};

// Reads `file` in a child process; a child that does not answer in 30 s is killed.
Answer read_in_child(const std::string& file)
{
  int fds[2];
  if(pipe(fds) != 0) { std::perror("pipe"); std::exit(EXIT_FAILURE); }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if(pid == 0)
  {
    close(fds[0]);
    alarm(30);
    allocation_limit = live_bytes + std::size_t(max_kilobytes) * 1000;
    Mesh m;
    const SMSP::Validation_report r = SMSP::IO::read_triangle_mesh(file, m);
    const std::string line = std::to_string(int(r.status)) + " " + r.message;
    if(write(fds[1], line.data(), line.size()) < 0) _exit(4);
    _exit(limit_hit ? 3 : 0);
  }
  close(fds[1]);
  Answer a;
  std::string text;
  char buffer[4096];
  for(ssize_t k; (k = read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(k));
  close(fds[0]);
  int wstatus = 0;
  rusage usage{};
  wait4(pid, &wstatus, 0, &usage);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  a.kilobytes = usage.ru_maxrss;
  a.crashed = !WIFEXITED(wstatus) || (WEXITSTATUS(wstatus) != 0 && WEXITSTATUS(wstatus) != 3);
  a.tried_too_much = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 3;
  const std::size_t space = text.find(' ');
  if(space != std::string::npos)
  {
    a.status = std::atoi(text.substr(0, space).c_str());
    a.message = text.substr(space + 1);
  }
  return a;
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// Mutations after which the file cannot hold what its header promises.
bool promises_too_much(const std::string& name)
{
  return contains(name, "+1e9") || contains(name, "=1e18") || contains(name, "+2^32") || contains(name, "V=2^64")
         || contains(name, "OFF BINARY over an ASCII body") || contains(name, "truncated to its header")
         || contains(name, ", face degree 4e9") || contains(name, "face degree past 2^32");
}

bool is_unmutated(const std::string& name)
{
  static const char* const plain[] = {"OFF", "COFF", "NOFF", "STOFF", "4OFF", "nOFF", "OFF BINARY", "OBJ",
                                      "PLY ascii", "PLY binary", "STL ascii", "STL binary",
                                      "STL binary with a 'solid' header", "OFF and counts on one line",
                                      "OFF ending in a comment", "PLY binary with a property of unknown type",
                                      "PLY ascii with two coordinates run together"};
  for(const char* p : plain)
    if(name == p) return true;
  return false;
}

} // namespace

int main()
{
  for(const char* mesh : {"data/dragknob.off", "data/spot.off"})
  {
    const smsp_test::Soup soup = read_soup(mesh);
    SMSP_CHECK(soup.points.size() > 100, mesh << ": read");
    const std::vector<smsp_test::Mutated_file> files = smsp_test::header_mutations(soup);
    double slowest = 0;
    long largest = 0;
    for(std::size_t i = 0; i < files.size(); ++i)
    {
      const smsp_test::Mutated_file& f = files[i];
      const std::string path = "file_limits_" + std::to_string(i) + f.extension;
      {
        std::ofstream out(path, std::ios::binary);
        out.write(f.bytes.data(), std::streamsize(f.bytes.size()));
      }
      const Answer a = read_in_child(path);
      std::remove(path.c_str());
      const std::string what = std::string(mesh) + ", " + f.name + " (" + std::to_string(f.bytes.size())
                               + " bytes): status " + std::to_string(a.status) + " '" + a.message + "', "
                               + std::to_string(a.seconds) + " s, " + std::to_string(a.kilobytes / 1000) + " MB";
      if(std::getenv("SMSP_VERBOSE")) std::cout << what << std::endl;
      slowest = std::max(slowest, a.seconds);
      largest = std::max(largest, a.kilobytes);
      SMSP_CHECK(!a.crashed && a.status >= 0 && !a.message.empty(), what << ": no answer");
      SMSP_CHECK(a.seconds <= max_seconds, what << ": too slow");
      SMSP_CHECK(a.kilobytes <= max_kilobytes && !a.tried_too_much, what << ": too much memory");
      if(promises_too_much(f.name))
        SMSP_CHECK(a.status == SMSP::ERROR_FILE_TOO_SHORT, what << ": not rejected as too short");
      if(f.name.compare(0, 13, "PLY property ") == 0 || f.name.compare(0, 19, "PLY vertex coordina") == 0
         || f.name == "PLY header without end_header" || f.name.compare(0, 14, "OFF edge count") == 0)
        SMSP_CHECK(a.status == SMSP::ERROR_MALFORMED_FILE, what << ": a header CGAL's reader misreads, not refused");
      if(is_unmutated(f.name))
        SMSP_CHECK(a.status == SMSP::OK, what << ": a valid file was rejected");
    }
    std::cout << mesh << ": " << files.size() << " files, slowest answer " << slowest << " s, largest peak "
              << largest / 1000 << " MB" << std::endl;
  }
  return smsp_finish();
}
