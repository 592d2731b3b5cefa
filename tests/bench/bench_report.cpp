// SPDX-License-Identifier: BSD-3-Clause
// Turns one benchmark run into ONE markdown table of medians and ratios.
//   bench_report DIR
// DIR holds what run_benchmarks.sh wrote:
//   *.json       Google Benchmark output; every repetition is kept and the
//                median is taken here (wall time, CPU time, counters)
//   process.tsv  whole processes: "first_frame SIZE FORMAT TOOL SECONDS
//                MAXRSS_KB CPU_SECONDS"
//   peak.tsv     peak memory: "peak SIZE FORMAT MAXRSS_KB BASELINE_KB VERTICES
//                TRIANGLES OPENMESH_BYTES ARRAY_BYTES HANDOVER_KB"
//   notes.txt    lines printed under the table
// Missing files or cases leave their rows out or marked "n/a".
#include "BenchInputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Samples = std::map<std::string, std::vector<double>>; // key -> one value per repetition

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double toMs(double t, const std::string& unit) {
  if (unit == "ns") {
    return t * 1e-6;
  }
  if (unit == "us") {
    return t * 1e-3;
  }
  if (unit == "s") {
    return t * 1e3;
  }
  return t;
}

// "load/ply/1M/ours/real_time" -> "load/ply/1M/ours"
std::string caseName(std::string run) {
  for (const char* tail : {"/real_time", "/manual_time", "/iterations:"}) {
    const auto at = run.find(tail);
    if (at != std::string::npos) {
      run.erase(at);
    }
  }
  return run;
}

// Reads every repetition: "<case>" is the real time in ms, "<case>#<counter>"
// each user counter.
void readBenchmarkJson(const std::string& path, Samples& out) {
  std::ifstream in(path);
  if (!in) {
    return;
  }
  std::stringstream text;
  text << in.rdbuf();
  // Google Benchmark writes nan and inf (a coefficient of variation of 0 / 0)
  // as bare words, which JSON does not have.
  std::string json = text.str();
  // Google Benchmark writes NaN and Infinity, which JSON does not have.
  for (const std::string word :
       {"-NaN", "NaN", "-Infinity", "Infinity", "-nan", "nan", "-inf", "inf"}) {
    for (std::size_t at = json.find(": " + word); at != std::string::npos;
         at = json.find(": " + word, at)) {
      json.replace(at + 2, word.size(), "null");
    }
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const std::exception&) {
    std::fprintf(stderr, "bench_report: %s is not JSON; skipped\n", path.c_str());
    return;
  }
  static const std::vector<std::string> known = {"name",
                                                 "family_index",
                                                 "per_family_instance_index",
                                                 "run_name",
                                                 "run_type",
                                                 "repetitions",
                                                 "repetition_index",
                                                 "threads",
                                                 "iterations",
                                                 "real_time",
                                                 "cpu_time",
                                                 "time_unit",
                                                 "aggregate_name",
                                                 "aggregate_unit",
                                                 "error_occurred",
                                                 "error_message"};
  for (const auto& b : doc.value("benchmarks", nlohmann::json::array())) {
    if (b.value("run_type", "") != "iteration" || b.value("error_occurred", false)) {
      continue;
    }
    const std::string key = caseName(b.value("run_name", b.value("name", "")));
    const std::string unit = b.value("time_unit", "ns");
    out[key].push_back(toMs(b.value("real_time", 0.0), unit));
    // CPU time per iteration (all threads of the process), in ms.
    out[key + "#cpu"].push_back(toMs(b.value("cpu_time", 0.0), unit));
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (it.value().is_number() &&
          std::find(known.begin(), known.end(), it.key()) == known.end()) {
        out[key + "#" + it.key()].push_back(it.value().get<double>());
      }
    }
  }
}

// Whitespace-separated rows; the first fields form the key, the rest values.
void readTable(const std::string& path, std::size_t keyFields, Samples& out) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<std::string> f;
    for (std::string s; row >> s;) {
      f.push_back(s);
    }
    if (f.size() <= keyFields || f[0][0] == '#') {
      continue;
    }
    std::string key = f[0];
    for (std::size_t i = 1; i < keyFields; ++i) {
      key += "/" + f[i];
    }
    for (std::size_t i = keyFields; i < f.size(); ++i) {
      try {
        out[key + "#" + std::to_string(i - keyFields)].push_back(std::stod(f[i]));
      } catch (const std::exception&) {
      }
    }
  }
}

class Report {
public:
  explicit Report(Samples s) : s_(std::move(s)) {}

  std::optional<double> med(const std::string& key) const {
    const auto it = s_.find(key);
    if (it == s_.end() || it->second.empty()) {
      return std::nullopt;
    }
    return median(it->second);
  }
  std::size_t count(const std::string& key) const {
    const auto it = s_.find(key);
    return it == s_.end() ? 0 : it->second.size();
  }

  void row(const std::string& area, const std::string& what, const std::string& ours,
           const std::string& baseline, const std::string& floor, const std::string& vsBase,
           const std::string& vsFloor, const std::string& target, const std::string& met) {
    rows_.push_back({area, what, ours, baseline, floor, vsBase, vsFloor, target, met});
  }
  void print() const {
    std::printf("| Area | Case | quatview | Baseline | Floor | quatview / baseline | "
                "quatview / floor | Target | Met |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---|---|\n");
    for (const auto& r : rows_) {
      std::printf("|");
      for (const auto& c : r) {
        std::printf(" %s |", c.c_str());
      }
      std::printf("\n");
    }
  }

private:
  Samples s_;
  std::vector<std::vector<std::string>> rows_;
};

std::string fmt(std::optional<double> v, const char* unit, int digits = -1) {
  if (!v) {
    return "n/a";
  }
  if (digits < 0) {
    const double a = std::fabs(*v);
    digits = a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f%s%s", digits, *v, *unit ? " " : "", unit);
  return buf;
}

std::optional<double> ratio(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || *b <= 0) {
    return std::nullopt;
  }
  return *a / *b;
}

std::string times(std::optional<double> r) {
  if (!r) {
    return "n/a";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, *r >= 100 ? "%.0fx" : *r >= 10 ? "%.1fx" : "%.2fx", *r);
  return buf;
}

// "3.24x (cpu 3.10x)": the wall-time ratio, and the same ratio by CPU time,
// which other processes on the machine disturb much less.
std::string times(std::optional<double> wall, std::optional<double> cpu) {
  if (!cpu) {
    return times(wall);
  }
  return times(wall) + " (cpu " + times(cpu) + ")";
}

std::string met(std::optional<double> r, double limit) {
  if (!r) {
    return "n/a";
  }
  return *r <= limit ? "**yes**" : "no";
}

std::string per(std::optional<double> ms, std::optional<double> n, double scale) {
  // ms per run / n items, in units of 1/scale ms
  if (!ms || !n || *n <= 0) {
    return "n/a";
  }
  return fmt(*ms / *n * scale, scale == 1e6 ? "ns" : "");
}

std::optional<double> perN(std::optional<double> ms, std::optional<double> n) {
  if (!ms || !n || *n <= 0) {
    return std::nullopt;
  }
  return *ms / *n * 1e6; // ns per item
}

std::string formatName(const std::string& ext) {
  // A torus input ("torus.ply") or ASCII PLY ("ascii.ply").
  if (ext.rfind("torus.", 0) == 0) {
    return formatName(ext.substr(6)) + ", torus";
  }
  if (ext == "ascii.ply") {
    return "PLY ASCII";
  }
  if (ext == "ply") {
    return "PLY binary";
  }
  if (ext == "stl") {
    return "STL binary";
  }
  if (ext == "obj") {
    return "OBJ";
  }
  return "OFF";
}

const char* readerName(const std::string& ext) {
  if (ext == "ply") {
    return "vtkPLYReader";
  }
  if (ext == "stl") {
    return "vtkSTLReader";
  }
  return "vtkOBJReader";
}

// A ratio far below 1 as "1/N" ("0.00x" says nothing).
std::string oneIn(std::optional<double> r) {
  if (!r || *r <= 0.0) {
    return "n/a";
  }
  char s[32];
  std::snprintf(s, sizeof s, "1/%.0f", 1.0 / *r);
  return s;
}

std::string reps(const Report& r, const std::string& key) {
  return " (n=" + std::to_string(r.count(key)) + ")";
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_report DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  Samples s;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".json") {
      readBenchmarkJson(e.path().string(), s);
    }
  }
  readTable(dir + "/process.tsv", 4, s); // first_frame/SIZE/FORMAT/TOOL#0 seconds, #1 KB
  readTable(dir + "/peak.tsv", 3, s);    // peak/SIZE/FORMAT#0.. values
  Report r(s);

  std::vector<std::string> sizes;
  for (const auto& g : qvbench::allSizes()) {
    if (r.count(std::string("load/ply/") + g.name + "/ours") ||
        r.count(std::string("orbit/") + g.name + "/ours") ||
        r.count(std::string("first_frame/") + g.name + "/ply/ours#0")) {
      sizes.push_back(g.name);
    }
  }
  auto targeted = [](const std::string& size) {
    return size == "1M" || size == "5M";
  };

  for (const std::string ext : {"ply", "stl", "obj"}) {
    for (const auto& size : sizes) {
      const std::string k = "load/" + ext + "/" + size + "/";
      if (!r.count(k + "ours")) {
        continue;
      }
      const auto ours = r.med(k + "ours"), vtk = r.med(k + "vtk"), bytes = r.med(k + "bytes");
      const auto cpu = [&](const char* c) {
        return r.med(k + c + "#cpu");
      };
      const bool t = targeted(size) && ext != "obj";
      r.row("load", std::string(formatName(ext)) + " " + size + reps(r, k + "ours"),
            fmt(ours, "ms"), fmt(vtk, "ms") + " " + readerName(ext),
            fmt(bytes, "ms") + " read bytes",
            times(ratio(ours, vtk), ratio(cpu("ours"), cpu("vtk"))),
            times(ratio(ours, bytes), ratio(cpu("ours"), cpu("bytes"))),
            t ? "≤ 1.0x VTK reader" : "—", t ? met(ratio(ours, vtk), 1.0) : "—");
    }
  }
  for (const auto& size : sizes) {
    const std::string k = "convert/" + size + "/";
    if (!r.count(k + "ours")) {
      continue;
    }
    const auto nv = r.med(k + "ours#vertices");
    const auto ours = perN(r.med(k + "ours"), nv), floor = perN(r.med(k + "memcpy"), nv);
    r.row("convert", "toPolyData " + size + reps(r, k + "ours"), fmt(ours, "ns/vertex"), "—",
          fmt(floor, "ns/vertex") + " memcpy", "—",
          times(ratio(ours, floor), ratio(r.med(k + "ours#cpu"), r.med(k + "memcpy#cpu"))),
          "≤ 3x memcpy", met(ratio(ours, floor), 3.0));
  }
  for (const auto& size : sizes) {
    const std::string k = "normals/" + size + "/";
    if (!r.count(k + "ours")) {
      continue;
    }
    const auto nv = r.med(k + "ours#vertices");
    const auto ours = perN(r.med(k + "ours"), nv), vtk = perN(r.med(k + "vtk"), nv),
               floor = perN(r.med(k + "memcpy"), nv);
    r.row("normals", "computeNormals " + size + reps(r, k + "ours"), fmt(ours, "ns/vertex"),
          fmt(vtk, "ns/vertex") + " vtkPolyDataNormals", fmt(floor, "ns/vertex") + " memcpy",
          times(ratio(ours, vtk), ratio(r.med(k + "ours#cpu"), r.med(k + "vtk#cpu"))),
          times(ratio(ours, floor), ratio(r.med(k + "ours#cpu"), r.med(k + "memcpy#cpu"))), "—",
          "—");
  }
  for (const std::string op : {"shear", "scale"}) {
    const std::string k = "apply/5Mv/";
    if (!r.count(k + op)) {
      continue;
    }
    const auto ours = r.med(k + op), floor = r.med(k + "memcpy");
    const auto nv = r.med(k + op + "#vertices");
    r.row("apply", op + " on 5M vertices" + reps(r, k + op),
          fmt(ours, "ms") + " (" + per(ours, nv, 1e6) + "/vertex)", "—",
          fmt(floor, "ms") + " memcpy", "—",
          times(ratio(ours, floor), ratio(r.med(k + op + "#cpu"), r.med(k + "memcpy#cpu"))),
          "≤ 3x memcpy", met(ratio(ours, floor), 3.0));
  }
  // Binary PLY and STL and OBJ on the grid and the torus: 0.7x f3d; the
  // text formats without a binary twin (ASCII PLY, OFF): 1.0x.
  for (const auto& size : sizes) {
    for (const std::string ext :
         {"ply", "stl", "obj", "torus.ply", "torus.stl", "torus.obj", "ascii.ply", "off"}) {
      const std::string k = "first_frame/" + size + "/" + ext + "/";
      if (!r.count(k + "ours#0")) {
        continue;
      }
      const double limit = (ext == "ascii.ply" || ext == "off") ? 1.0 : 0.7;
      const auto ours = r.med(k + "ours#0"), f3d = r.med(k + "f3d#0");
      const std::string oursText = fmt(ours, "s");
      char target[32];
      std::snprintf(target, sizeof target, "≤ %.1fx f3d", limit);
      r.row("file to first frame", formatName(ext) + " " + size + reps(r, k + "ours#0"), oursText,
            f3d ? fmt(f3d, "s") + " f3d" : "n/a (f3d not installed)", "—",
            times(ratio(ours, f3d), ratio(r.med(k + "ours#2"), r.med(k + "f3d#2"))), "—", target,
            met(ratio(ours, f3d), limit));
    }
  }
  // The same runs' peak memory (max RSS of the whole process).
  for (const auto& size : sizes) {
    for (const std::string ext : {"ply", "torus.ply"}) {
      const std::string k = "first_frame/" + size + "/" + ext + "/";
      const auto ours = r.med(k + "ours#1"), f3d = r.med(k + "f3d#1");
      if (!ours) {
        continue;
      }
      const auto mib = [](std::optional<double> kb) {
        return kb ? std::optional<double>(*kb / 1024.0) : std::nullopt;
      };
      r.row("peak memory, file to first frame", formatName(ext) + " " + size,
            fmt(mib(ours), "MiB", 0), f3d ? fmt(mib(f3d), "MiB", 0) + " f3d" : "n/a", "—",
            times(ratio(ours, f3d)), "—", size == "5M" ? "≤ 1.2x f3d" : "—",
            size == "5M" ? met(ratio(ours, f3d), 1.2) : "—");
    }
  }
  // The first drag right after opening (bench_first_drag).
  for (const auto& size : sizes) {
    const std::string k = "first_drag/" + size;
    const auto first = r.med(k + "#first_frame_ms"), slowest = r.med(k + "#slowest_frame_ms");
    if (!first) {
      continue;
    }
    r.row("first drag after opening", "press and first move, " + size + " torus", fmt(first, "ms"),
          "—", "slowest of 40 moves " + fmt(slowest, "ms"), "—", "—", "≤ 100 ms",
          *first <= 100.0 ? "**yes**" : "no");
  }
  // The probe under a moving cursor (bench_probe).
  for (const auto& size : sizes) {
    const std::string k = "probe/" + size + "/";
    if (!r.count(k + "pick/locator")) {
      continue;
    }
    const auto located = r.med(k + "pick/locator"), plain = r.med(k + "pick/vtkCellPicker");
    const auto build = r.med(k + "pick/locator#locator_build_ms");
    r.row("probe", "pick, " + size + " torus" + reps(r, k + "pick/locator"), fmt(located, "ms", 3),
          fmt(plain, "ms") + " vtkCellPicker alone", "locator built once in " + fmt(build, "ms"),
          oneIn(ratio(located, plain)), "—", "≤ 30 ms",
          located ? (*located <= 30.0 ? "**yes**" : "no") : "n/a");
    const auto hover = r.med(k + "hover");
    r.row("probe", "hover (pick, label, frame), " + size + reps(r, k + "hover"), fmt(hover, "ms"),
          "—", "—", "—", "—", "≤ 30 ms", hover ? (*hover <= 30.0 ? "**yes**" : "no") : "n/a");
  }
  for (const auto& size : sizes) {
    const std::string k = "orbit/" + size + "/";
    if (!r.count(k + "ours")) {
      continue;
    }
    const auto ours = r.med(k + "ours"), vtk = r.med(k + "vtk"), bare = r.med(k + "bare");
    const bool fast = ours && *ours <= 50.0;
    const auto styleRatio = ratio(ours, vtk);
    const auto cpu = [&](const char* c) {
      return r.med(k + c + "#cpu_ms");
    };
    r.row("orbit frame", "800x600, " + size + " triangles" + reps(r, k + "ours"), fmt(ours, "ms"),
          fmt(vtk, "ms") + " VTK trackball style", fmt(bare, "ms") + " render only",
          times(styleRatio, ratio(cpu("ours"), cpu("vtk"))),
          times(ratio(ours, bare), ratio(cpu("ours"), cpu("bare"))), "≤ 50 ms",
          ours ? (fast ? "**yes**" : "no") : "n/a");
    if (r.count(k + "lod")) {
      const auto lod = r.med(k + "lod"), release = r.med(k + "lod#release_ms");
      const auto proxyMs = r.med(k + "lod#proxy_ms"), proxyTri = r.med(k + "lod#proxy_triangles");
      char what[160];
      if (proxyTri) {
        std::snprintf(what, sizeof what, "proxy %.0fk triangles, made in %s; release frame %s",
                      *proxyTri / 1e3, fmt(proxyMs, "ms").c_str(), fmt(release, "ms").c_str());
      } else {
        std::snprintf(what, sizeof what, "no proxy (below the threshold); release frame %s",
                      fmt(release, "ms").c_str());
      }
      r.row("orbit frame, level of detail", "800x600, " + size + reps(r, k + "lod"), fmt(lod, "ms"),
            fmt(ours, "ms") + " full resolution", what, times(ratio(lod, ours)), "—",
            "≤ 50 ms while dragging", lod ? (*lod <= 50.0 ? "**yes**" : "no") : "n/a");
    }
    const auto so = r.med(k + "ours#style_ms"), sv = r.med(k + "vtk#style_ms");
    r.row("orbit style cost", "per frame, " + size, fmt(so, "ms", 3),
          fmt(sv, "ms", 3) + " VTK trackball style", "—", "—", "—",
          "adds nothing measurable vs VTK",
          so && sv ? (*so - *sv <= 0.5 ? "**yes**" : "no") : "n/a");
  }
  for (const auto& size : sizes) {
    for (const std::string ext : {"ply", "stl", "obj"}) {
      const std::string k = "peak/" + size + "/" + ext + "#";
      if (!r.count(k + "0")) {
        continue;
      }
      const auto rss = r.med(k + "0"), base = r.med(k + "1"), tri = r.med(k + "3"),
                 om = r.med(k + "4"), arrays = r.med(k + "5"), handover = r.med(k + "6");
      if (!rss || !base || !tri || !om || !arrays || *tri <= 0) {
        continue;
      }
      const double used = (*rss - *base) * 1024.0 / *tri;
      const double need = (*om + *arrays) / *tri;
      char needText[96];
      std::snprintf(needText, sizeof needText, "%.0f B OpenMesh %.0f + arrays %.0f", need,
                    *om / *tri, *arrays / *tri);
      const std::string floorText = handover ? fmt((*handover - *base) * 1024.0 / *tri, "B", 0) +
                                                   " without Scene::add's copies"
                                             : "n/a";
      r.row("peak memory / triangle", std::string(formatName(ext)) + " " + size, fmt(used, "B", 0),
            needText, floorText, times(used / need),
            handover ? times((*handover - *base) * 1024.0 / *tri / need) : "n/a",
            "≤ 1.5x mesh + arrays", met(used / need, 1.5));
    }
  }
  r.print();
  std::ifstream notes(dir + "/notes.txt");
  std::string line;
  bool first = true;
  while (std::getline(notes, line)) {
    if (first) {
      std::printf("\n");
      first = false;
    }
    std::printf("%s\n", line.c_str());
  }
  return 0;
}
