// Output files: HDF5 snapshots read back with the HDF5 C API, the XDMF index,
// series (HDF5 and CSV), the JSON summary, the progress line, and errors.
#include <catch2/catch.hpp>

// The engine links HDF5 privately; Debian keeps hdf5.h in a subdirectory.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "io/progress.hpp"
#include "io/series_csv.hpp"
#include "io/snapshot_writer.hpp"
#include "io/summary_json.hpp"
#include "io/xdmf.hpp"
#include "parallel/threads.hpp"
#include "test_support.hpp"

using namespace sphlua;
namespace fs = std::filesystem;
using sphlua::test::slurp;
using TempDir = sphlua::test::TempDir;

namespace {


size_t count(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t pos = hay.find(needle); pos != std::string::npos; pos = hay.find(needle, pos + 1)) ++n;
  return n;
}

// Minimal HDF5 readers for the checks.
struct File {
  hid_t id;
  explicit File(const fs::path& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) { REQUIRE(id >= 0); }
  ~File() { H5Fclose(id); }

  template <class T>
  T attr(const std::string& obj, const char* name, hid_t mem_type) const {
    T v{};
    hid_t a = H5Aopen_by_name(id, obj.c_str(), name, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(a >= 0);
    CHECK(H5Aread(a, mem_type, &v) >= 0);
    H5Aclose(a);
    return v;
  }
  double attr_double(const std::string& obj, const char* name) const { return attr<double>(obj, name, H5T_NATIVE_DOUBLE); }
  long long attr_ll(const std::string& obj, const char* name) const { return attr<long long>(obj, name, H5T_NATIVE_LLONG); }
  std::string attr_string(const std::string& obj, const char* name) const {
    hid_t a = H5Aopen_by_name(id, obj.c_str(), name, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(a >= 0);
    hid_t t = H5Aget_type(a);
    CHECK(H5Tis_variable_str(t) > 0);
    CHECK(H5Tget_cset(t) == H5T_CSET_UTF8);
    char* p = nullptr;
    CHECK(H5Aread(a, t, &p) >= 0);
    std::string s = p ? p : "";
    H5free_memory(p);
    H5Tclose(t);
    H5Aclose(a);
    return s;
  }
  // Returns the data; `dims` gets the shape.
  std::vector<double> dataset(const std::string& path, std::vector<hsize_t>& dims) const {
    hid_t d = H5Dopen2(id, path.c_str(), H5P_DEFAULT);
    REQUIRE(d >= 0);
    hid_t s = H5Dget_space(d);
    dims.assign(static_cast<size_t>(H5Sget_simple_extent_ndims(s)), 0);
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(s)));
    if (!v.empty()) CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
    H5Sclose(s);
    H5Dclose(d);
    return v;
  }
  bool exists(const std::string& path) const { return H5Lexists(id, path.c_str(), H5P_DEFAULT) > 0; }
  hsize_t children(const std::string& group) const {
    H5G_info_t info;
    REQUIRE(H5Gget_info_by_name(id, group.c_str(), &info, H5P_DEFAULT) >= 0);
    return info.nlinks;
  }
};

// Snapshot k of a small 2-D set: 4 particles, values that differ per snapshot.
std::vector<FieldData> fields_2d(int k) {
  std::vector<FieldData> f;
  f.push_back({"x", 2, {0.1 + k, 0.2, 0.3, 0.4 + k, 0.5, 0.6, 0.7, 1.0 / 3.0}});
  f.push_back({"v", 2, {1, -1, 2, -2, 3, -3, 4, -4.0 * k}});
  f.push_back({"rho", 1, {7850.0 + k, 7851, 7852, 7853.125}});
  f.push_back({"body", 1, {0, 0, 1, 1}});  // integer-ish field, stored as double
  f.push_back({"S", 4, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.0 + k}});
  return f;
}

template <class F>
std::string runtime_error_text(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  FAIL("expected std::runtime_error");
  return {};
}

}  // namespace

TEST_CASE("snapshots round-trip through HDF5 exactly", "[io]") {
  TempDir tmp;
  {
    SnapshotWriter w(tmp.path.string(), "run", 2);
    for (int k = 0; k < 3; ++k) w.write(100L * k, 1e-6 * k + 1.0 / 7.0, fields_2d(k));
    CHECK(w.snapshots_written() == 3);
    w.close();
  }
  File f(tmp.path / "run.h5");
  CHECK(f.attr<int>("/", "dim", H5T_NATIVE_INT) == 2);
  CHECK(!f.attr_string("/", "sphlua_version").empty());
  CHECK(f.children("/snapshots") == 3);
  for (int k = 0; k < 3; ++k) {
    const std::string g = "/snapshots/00000" + std::to_string(k);
    CHECK(f.attr_double(g, "time") == 1e-6 * k + 1.0 / 7.0);
    CHECK(f.attr_ll(g, "step") == 100 * k);
    CHECK(f.attr_ll(g, "particles") == 4);
    const auto expect = fields_2d(k);
    for (const auto& e : expect) {
      std::vector<hsize_t> dims;
      CHECK(f.dataset(g + "/" + e.name, dims) == e.data);
      if (e.components == 1) {
        CHECK(dims == std::vector<hsize_t>{4});
      } else {
        CHECK(dims == std::vector<hsize_t>{4, static_cast<hsize_t>(e.components)});
      }
    }
    std::vector<hsize_t> dims;
    const auto p3 = f.dataset(g + "/position3", dims);
    CHECK(dims == std::vector<hsize_t>{4, 3});
    for (int i = 0; i < 4; ++i) {
      CHECK(p3[i * 3 + 0] == expect[0].data[i * 2 + 0]);
      CHECK(p3[i * 3 + 1] == expect[0].data[i * 2 + 1]);
      CHECK(p3[i * 3 + 2] == 0.0);
    }
  }
}

// The writer puts the datasets' bytes into the file itself, in blocks from
// two threads, where HDF5 allocated them (io/snapshot_writer.cpp). The
// reference is HDF5 writing them: the files must be the same bytes, over
// several blocks of rows and a partial last one, in 2-D (position3 padded)
// and 3-D.
TEST_CASE("snapshots written straight to the file are byte for byte HDF5's own", "[io]") {
  TempDir tmp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 20001;
  set_threads(2);
  for (int dim : {2, 3}) {
    std::vector<std::vector<FieldData>> snaps(2);
    for (auto& f : snaps)
      for (const auto& [name, c] : std::vector<std::pair<std::string, int>>{{"v", dim}, {"x", dim}, {"S", 9}, {"rho", 1}}) {
        FieldData d{name, c, std::vector<double>(n * static_cast<std::size_t>(c))};
        for (double& x : d.data) x = u(rng);
        f.push_back(std::move(d));
      }
    const fs::path a = tmp.path / ("direct" + std::to_string(dim)), b = tmp.path / ("hdf5" + std::to_string(dim));
    {
      SnapshotWriter direct(a.string(), "run", dim), hdf5(b.string(), "run", dim);
      hdf5.set_direct_writes(false);
      for (int k = 0; k < 2; ++k) {
        direct.write(k, 0.5 * k, snaps[k]);
        hdf5.write(k, 0.5 * k, snaps[k]);
      }
      CHECK(direct.direct_writes() == 2);
      CHECK(hdf5.direct_writes() == 0);
    }
    for (int k = 0; k < 2; ++k) {
      const std::string name = "run_snapshots/00000" + std::to_string(k) + ".h5";
      const std::string bytes = slurp(a / name);
      CHECK(bytes.size() > n * (2 * dim + 13) * sizeof(double));
      CHECK(bytes == slurp(b / name));
      File f(a / name);
      std::vector<hsize_t> dims;
      for (const auto& e : snaps[k]) CHECK(f.dataset("/" + e.name, dims) == e.data);
      const auto p3 = f.dataset("/position3", dims);
      REQUIRE(p3.size() == 3 * n);
      bool same = true;
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) same = same && p3[i * 3 + c] == (c < dim ? snaps[k][1].data[i * dim + c] : 0.0);
      CHECK(same);
    }
  }
  set_threads(1);
}

TEST_CASE("XDMF index references every snapshot and dataset", "[io]") {
  TempDir tmp;
  SnapshotWriter w(tmp.path.string(), "run", 2);
  REQUIRE(fs::exists(tmp.path / "run.xdmf"));  // valid from the start
  for (int k = 0; k < 3; ++k) w.write(k, 0.5 * k, fields_2d(k));
  w.close();
  const std::string x = slurp(tmp.path / "run.xdmf");
  CHECK(count(x, "<Grid ") == 4);  // the temporal collection + 3 snapshots
  CHECK(count(x, "</Grid>") == 4);
  CHECK(count(x, "CollectionType=\"Temporal\"") == 1);
  CHECK(count(x, "TopologyType=\"Polyvertex\" NumberOfElements=\"4\"") == 3);
  CHECK(count(x, "<Time Value=\"1\"/>") == 1);
  CHECK(x.find("run.h5:/snapshots/000003") == std::string::npos);
  for (const char* g : {"000000", "000001", "000002"}) {
    CHECK(x.find(std::string("run.h5:/snapshots/") + g + "/position3</DataItem>") != std::string::npos);
    CHECK(x.find(std::string("run.h5:/snapshots/") + g + "/rho</DataItem>") != std::string::npos);
  }
  // 2-D vectors and 2x2 tensors become per-component scalars.
  CHECK(count(x, "Attribute Name=\"v_x\"") == 3);
  CHECK(count(x, "Attribute Name=\"v_y\"") == 3);
  CHECK(count(x, "Attribute Name=\"S_yx\"") == 3);
  CHECK(count(x, "Attribute Name=\"x_x\"") == 3);
  CHECK(count(x, "Attribute Name=\"rho\" AttributeType=\"Scalar\"") == 3);
  // The atomic rewrite leaves no temporary behind.
  for (const auto& e : fs::directory_iterator(tmp.path))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE("XDMF attribute types in 3-D", "[io]") {
  XdmfSnapshot s{"000007", 2.5, 10, {{"x", 3}, {"v", 3}, {"S", 9}, {"p", 1}, {"q", 2}}};
  const std::string x = xdmf_document("a.h5", "a", 3, {s});
  CHECK(x.find("Name=\"v\" AttributeType=\"Vector\"") != std::string::npos);
  CHECK(x.find("Name=\"S\" AttributeType=\"Tensor\"") != std::string::npos);
  CHECK(x.find("Name=\"p\" AttributeType=\"Scalar\"") != std::string::npos);
  CHECK(x.find("Name=\"q_1\"") != std::string::npos);
  CHECK(x.find("Dimensions=\"10 9\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">a.h5:/snapshots/000007/S<") !=
        std::string::npos);
}

TEST_CASE("snapshots written before a crash stay readable", "[io]") {
  TempDir tmp;
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    // Child: two snapshots, then die without closing anything.
    try {
      SnapshotWriter w(tmp.path.string(), "run", 2);
      w.write(1, 0.1, fields_2d(0));
      w.write(2, 0.2, fields_2d(1));
      ::_exit(0);
    } catch (...) {
      ::_exit(1);
    }
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  File f(tmp.path / "run.h5");
  CHECK(f.children("/snapshots") == 2);
  std::vector<hsize_t> dims;
  CHECK(f.dataset("/snapshots/000001/rho", dims) == fields_2d(1)[2].data);
  CHECK(f.attr_double("/snapshots/000001", "time") == 0.2);
}

TEST_CASE("series round-trip through HDF5", "[io]") {
  TempDir tmp;
  std::map<std::string, Series> series;
  series["energy"] = {{0.0, 0.1, 0.2}, {1.0, 0.5, 1.0 / 3.0}};
  series["probe/x"] = {{0.05}, {-2.0}};
  series["empty"] = {};
  {
    SnapshotWriter w(tmp.path.string(), "s", 1);
    w.write(0, 0.0, {{"x", 1, {0.5, 1.5}}});
    w.write_series(series);
    series["energy"].t.push_back(0.3);  // written twice: the second replaces the first
    series["energy"].value.push_back(9.0);
    w.write_series(series);
    Series bad{{1, 2}, {1}};
    CHECK_THROWS_AS(w.write_series({{"bad", bad}}), std::invalid_argument);
    w.close();
    CHECK_THROWS_AS(w.write(1, 1.0, {{"x", 1, {0.5}}}), std::logic_error);
  }
  File f(tmp.path / "s.h5");
  std::vector<hsize_t> dims;
  CHECK(f.dataset("/series/energy/t", dims) == series["energy"].t);
  CHECK(f.dataset("/series/energy/value", dims) == series["energy"].value);
  CHECK(dims == std::vector<hsize_t>{4});
  CHECK(f.dataset("/series/probe_x/value", dims) == std::vector<double>{-2.0});
  CHECK(f.attr_string("/series/probe_x", "name") == "probe/x");
  CHECK(f.dataset("/series/empty/t", dims).empty());
  CHECK(!f.exists("/series/bad"));
}

TEST_CASE("snapshot edge cases", "[io]") {
  TempDir tmp;
  SnapshotWriter w((tmp.path / "nested" / "dir").string(), "e", 3);  // directories are created
  w.write(0, 0.0, {{"x", 3, {}}, {"rho", 1, {}}});                      // no particles
  const auto good = [] { return std::vector<FieldData>{{"x", 3, {1, 2, 3}}, {"rho", 1, {1}}}; };
  auto f = good();
  f[1].data.push_back(2);  // particle count mismatch
  CHECK_THROWS_AS(w.write(1, 1.0, f), std::invalid_argument);
  f = good();
  f.push_back(f[1]);  // duplicate name
  CHECK_THROWS_AS(w.write(1, 1.0, f), std::invalid_argument);
  f = good();
  f[1].name = "a/b";
  CHECK_THROWS_AS(w.write(1, 1.0, f), std::invalid_argument);
  f = good();
  f[0].components = 2;  // x must have dim components
  f[0].data = {1, 2};
  CHECK_THROWS_AS(w.write(1, 1.0, f), std::invalid_argument);
  CHECK_THROWS_AS(w.write(1, 1.0, {{"rho", 1, {1}}}), std::invalid_argument);  // no x
  CHECK(w.snapshots_written() == 1);
  w.write(1, 1.0, good());
  w.close();
  File h(tmp.path / "nested" / "dir" / "e.h5");
  CHECK(h.children("/snapshots") == 2);
  CHECK(h.attr_ll("/snapshots/000000", "particles") == 0);
  CHECK(h.attr_ll("/snapshots/000001", "particles") == 1);
  CHECK_THROWS_AS(SnapshotWriter(tmp.path.string(), "e", 4), std::invalid_argument);
  CHECK_THROWS_AS(SnapshotWriter(tmp.path.string(), "a/b", 2), std::invalid_argument);
}

TEST_CASE("unwritable output locations throw with the path", "[io]") {
  TempDir tmp;
  const std::string msg1 = runtime_error_text([] { SnapshotWriter w("/proc/nonexistent/out", "run", 2); });
  CHECK_THAT(msg1, Catch::Contains("/proc/nonexistent/out"));

  const fs::path file = tmp.path / "regular";
  std::ofstream(file) << "x";
  const std::string under = (file / "sub").string();
  const std::string msg2 = runtime_error_text([&] { SnapshotWriter w(under, "run", 2); });
  CHECK_THAT(msg2, Catch::Contains(under));

  const std::string csv = (file / "s.csv").string();
  CHECK_THAT(runtime_error_text([&] { write_series_csv(csv, {}); }), Catch::Contains(csv));
  const std::string json = "/proc/nonexistent/summary.json";
  CHECK_THAT(runtime_error_text([&] { write_summary_json(json, "{}"); }), Catch::Contains(json));

  // The HDF5 file itself cannot be created: a directory stands in its way.
  fs::create_directories(tmp.path / "run.h5");
  const std::string msg3 = runtime_error_text([&] { SnapshotWriter w(tmp.path.string(), "run", 2); });
  CHECK_THAT(msg3, Catch::Contains((tmp.path / "run.h5").string()));
}

TEST_CASE("series CSV content", "[io]") {
  TempDir tmp;
  std::map<std::string, Series> series;
  series["a"] = {{0.0, 0.5}, {1.0, -2.0}};
  series["b,\"c\""] = {{0.1}, {3.0}};
  const fs::path p = tmp.path / "run_series.csv";
  write_series_csv(p.string(), series);
  CHECK(slurp(p) == "series,t,value\na,0,1\na,0.5,-2\n\"b,\"\"c\"\"\",0.10000000000000001,3\n");
  CHECK(std::strtod("0.10000000000000001", nullptr) == 0.1);
  Series bad{{1.0}, {}};
  CHECK_THROWS_AS(write_series_csv(p.string(), {{"bad", bad}}), std::invalid_argument);
  CHECK(slurp(p).rfind("series,t,value\na,0,1", 0) == 0);  // a failed write leaves the old file
}

TEST_CASE("run summary JSON", "[io]") {
  RunStats st;
  st.wall_time_s = 12.5;
  st.steps = 1234;
  st.particles = 400;
  st.particle_steps_per_second = 1234.0 * 400 / 12.5;
  st.pair_interactions_per_second = std::nan("");
  st.t_final = 5.9e-5;
  st.stop_reason = "t_end";
  st.pass_time_s = {{"density", 1.5}, {"forces", 8.25}};
  const auto j = nlohmann::json::parse(run_stats_json(st));
  for (const char* k : {"wall_time_s", "steps", "particles", "particle_steps_per_second",
                        "pair_interactions_per_second", "t_final", "stop_reason", "pass_time_s"})
    CHECK(j.contains(k));
  CHECK(j["steps"] == 1234);
  CHECK(j["wall_time_s"] == 12.5);
  CHECK(j["stop_reason"] == "t_end");
  CHECK(j["pair_interactions_per_second"].is_null());
  CHECK(j["pass_time_s"]["forces"] == 8.25);
  CHECK(nlohmann::json::parse(run_stats_json(RunStats{}, -1))["pass_time_s"].is_object());

  TempDir tmp;
  const fs::path p = tmp.path / "summary.json";
  write_summary_json(p.string(), R"({"run": )" + run_stats_json(st) + R"(, "deck": "impact.lua"})");
  const auto back = nlohmann::json::parse(slurp(p));
  CHECK(back["run"]["particles"] == 400);
  CHECK(back["deck"] == "impact.lua");
  CHECK_THROWS_AS(write_summary_json(p.string(), "{not json"), std::invalid_argument);
}

TEST_CASE("progress line format and rate limit", "[io]") {
  CHECK(ProgressLine::format(1.23e-5, 5.9e-5, 1234, 3.8e-8, 3.1606) ==
        "t = 1.23e-05 / 5.9e-05 s (21%)  step 1234  dt 3.8e-08  ETA 12 s");
  CHECK_THAT(ProgressLine::format(1, 100, 1, 0.1, 60), Catch::EndsWith("ETA 99 min 00 s"));
  CHECK_THAT(ProgressLine::format(0, 1, 0, 0.1, 0), !Catch::Contains("ETA"));

  std::FILE* out = std::tmpfile();
  REQUIRE(out);
  {
    ProgressLine p(true, out);
    p.update(0.1, 1, 1, 0.1, 0.0);   // drawn
    p.update(0.2, 1, 2, 0.1, 0.1);   // too soon
    p.update(0.3, 1, 3, 0.1, 0.2);   // too soon
    p.update(0.4, 1, 4, 0.1, 0.6);   // drawn
    p.update(0.5, 1, 5, 0.1, 0.7);   // pending, drawn by finish
    p.finish();
    p.finish();
  }
  std::rewind(out);
  std::string s;
  for (int c; (c = std::fgetc(out)) != EOF;) s += static_cast<char>(c);
  std::fclose(out);
  CHECK(count(s, "\r") == 3);
  CHECK(count(s, "\n") == 1);
  CHECK(s.find("step 2 ") == std::string::npos);
  CHECK(s.find("step 5 ") != std::string::npos);

  std::FILE* quiet = std::tmpfile();
  ProgressLine off(false, quiet);
  off.update(0.5, 1, 1, 0.1, 10);
  off.finish();
  CHECK(std::ftell(quiet) == 0);
  std::fclose(quiet);
}
