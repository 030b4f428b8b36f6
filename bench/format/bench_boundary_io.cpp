// bench_boundary_io: streams SIZE MB of boundary data through BoundaryWriter
// and read_file (with full validation) and compares with a raw write()/read()
// of the same number of bytes in 4 MiB blocks (what `dd bs=4M conv=fsync`
// does). Every write ends with fsync; before every read the file's pages are
// dropped from the page cache (posix_fadvise DONTNEED), so reads come from
// the disk. Prints a Markdown table and writes it to --results.
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hycoast/app.hpp"
#include "hycoast/boundary_file.hpp"
#include "hycoast/input_error.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU seconds (user + system) of this process so far: on a shared machine the
// wall time also counts waiting for a core, the CPU time does not.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
}

// Wall and CPU seconds of one operation.
struct Timing {
  double wall = 0.0, cpu = 0.0;
};
template <class F>
Timing timed(F f) {
  const auto start = Clock::now();
  const double cpu_start = cpu_seconds();
  f();
  return Timing{seconds_since(start), cpu_seconds() - cpu_start};
}

void drop_from_page_cache(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error(path + ": cannot open");
  ::fdatasync(fd);
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
  ::close(fd);
}

void raw_write(const std::string& path, std::size_t bytes) {
  std::vector<char> block(std::size_t{4} << 20, 'x');
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot create");
  for (std::size_t done = 0; done < bytes;) {
    const std::size_t n = std::min(block.size(), bytes - done);
    const ssize_t w = ::write(fd, block.data(), n);
    if (w <= 0) throw std::runtime_error(path + ": write failed");
    done += static_cast<std::size_t>(w);
  }
  ::fsync(fd);
  ::close(fd);
}

// Reads the file in 4 MiB blocks, into one reused block (`into_memory` false,
// what dd does) or into a new buffer of the file's size (what any reader that
// returns the whole file in memory must at least do: every page is new).
void raw_read(const std::string& path, std::size_t bytes, bool into_memory) {
  constexpr std::size_t kBlock = std::size_t{4} << 20;
  std::unique_ptr<char[]> buffer(new char[into_memory ? bytes + kBlock : kBlock]);
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error(path + ": cannot open");
  std::size_t done = 0;
  while (true) {
    const ssize_t n = ::read(fd, buffer.get() + (into_memory ? done : 0), kBlock);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (done != bytes) throw std::runtime_error(path + ": short read");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Boundary-file I/O benchmark: hycoast format vs raw write/read of the same bytes", "bench_boundary_io"};
  double size_mb = 1024.0;
  std::size_t stations = 4, layers = 20;
  std::string directory = ".", results = "bench_boundary_io.md";
  app.add_option("--size-mb", size_mb, "payload to stream, MB (1 MB = 2^20 bytes)")->check(CLI::PositiveNumber);
  app.add_option("--stations", stations, "stations in the file")->check(CLI::Range(1, 10000));
  app.add_option("--layers", layers, "sigma layers")->check(CLI::Range(1, 1000));
  app.add_option("--dir", directory, "folder for the temporary files (deleted afterwards)");
  app.add_option("--results", results, "Markdown file for the table");
  return hycoast::run_app(app, argc, argv, [&] {
    using namespace hycoast::boundary;
    const auto wall_start = Clock::now();
    Header header;
    for (std::size_t s = 0; s < stations; ++s) header.stations.push_back({"P" + std::to_string(s), 20.0, 0.1 * s, 0.7});
    for (std::size_t k = 0; k <= layers; ++k) header.sigma_interfaces.push_back(-1.0 + double(k) / double(layers));
    header.bed_x = {0.0, 20.0, 40.0};
    header.bed_z = {-0.7, -0.7, 0.3};
    header.provenance.output_interval = 0.01;
    header.provenance.case_text = "# bench_boundary_io\n";
    const std::size_t S = stations, K = layers;
    const std::size_t values_per_record = 1 + S + S * K + 2 * S * (K + 1);
    const std::size_t record_bytes = values_per_record * sizeof(double);
    const std::size_t records = static_cast<std::size_t>(size_mb * 1048576.0 / record_bytes);
    const std::size_t payload = records * record_bytes;

    // A cycle of 1000 distinct valid records (a 2 s wave), re-timed as it repeats.
    std::vector<Record> cycle(1000);
    for (std::size_t n = 0; n < cycle.size(); ++n) {
      Record& r = cycle[n];
      const double phase = 2.0 * M_PI * double(n) / double(cycle.size());
      for (std::size_t s = 0; s < S; ++s) {
        const double eta = 0.05 * std::cos(phase - 0.1 * s);
        r.eta.push_back(eta);
        for (std::size_t k = 0; k < K; ++k) r.u.push_back(0.2 * std::cos(phase - 0.1 * s) * (1.0 + 0.01 * k));
        for (std::size_t kk = 0; kk <= K; ++kk) {
          r.w.push_back(0.1 * std::sin(phase) * double(kk) / double(K));
          r.z_interface.push_back(sigma_to_z(header.sigma_interfaces[kk], eta, 0.7));
        }
      }
    }
    const std::string nc_path = directory + "/bench_boundary_io." + std::to_string(::getpid()) + ".nc";
    const std::string raw_path = directory + "/bench_boundary_io." + std::to_string(::getpid()) + ".raw";

    std::fprintf(stderr, "bench_boundary_io: %zu records of %zu bytes (%.0f MB) to %s\n", records, record_bytes,
                 payload / 1048576.0, directory.c_str());
    const Timing t_write = timed([&] {
      BoundaryWriter writer(nc_path, header);
      for (std::size_t n = 0; n < records; ++n) {
        Record& r = cycle[n % cycle.size()];
        r.time = 0.01 * double(n);
        writer.append(r);
      }
      writer.close();
    });
    std::ifstream probe(nc_path, std::ios::binary | std::ios::ate);
    const double file_mb = static_cast<double>(probe.tellg()) / 1048576.0;
    drop_from_page_cache(nc_path);
    std::size_t records_read = 0;
    const Timing t_read = timed([&] { records_read = read_file(nc_path).time_count(); });
    if (records_read != records) throw std::runtime_error("read back " + std::to_string(records_read) + " records");

    const Timing t_raw_write = timed([&] { raw_write(raw_path, payload); });
    drop_from_page_cache(raw_path);
    const Timing t_raw_read = timed([&] { raw_read(raw_path, payload, false); });
    drop_from_page_cache(raw_path);
    const Timing t_raw_read_memory = timed([&] { raw_read(raw_path, payload, true); });
    std::remove(nc_path.c_str());
    std::remove(raw_path.c_str());

    const double mb = payload / 1048576.0;
    char table[4096];
    auto row = [&](const char* name, Timing t, Timing raw) {
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.0f | %.2f |\n", name, t.wall, t.cpu, mb / t.wall,
                    raw.wall / t.wall);
      return std::string(line);
    };
    std::snprintf(table, sizeof table, "%s",
                  ("| operation | wall s | CPU s | MB/s (wall) | speed vs raw (wall) |\n"
                   "|---|---:|---:|---:|---:|\n" +
                   row("raw write (4 MiB blocks + fsync)", t_raw_write, t_raw_write) +
                   row("BoundaryWriter (append + close: validated, fsync)", t_write, t_raw_write) +
                   row("raw read, one 4 MiB block reused (page cache dropped)", t_raw_read, t_raw_read) +
                   row("raw read into a new buffer of the file's size (page cache dropped)", t_raw_read_memory,
                       t_raw_read) +
                   row("read_file (page cache dropped, full validation; vs raw read into memory)", t_read,
                       t_raw_read_memory))
                      .c_str());
    char head[512];
    std::snprintf(head, sizeof head,
                  "payload %.0f MB = %zu records x %zu stations x %zu layers (%zu bytes/record); NetCDF file %.0f MB\n\n",
                  mb, records, S, K, record_bytes, file_mb);
    std::printf("%s%s", head, table);
    std::ofstream(results) << head << table;
    std::printf("bench_boundary_io: %.1f s wall, %zu records written and read, %.0f MB/s write, %.0f MB/s read\n",
                seconds_since(wall_start), records, mb / t_write.wall, mb / t_read.wall);
    return hycoast::kExitSuccess;
  });
}
