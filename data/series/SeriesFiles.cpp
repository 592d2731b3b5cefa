// SPDX-License-Identifier: BSD-3-Clause
#include "series/SeriesFiles.h"

#include "fileio/ContainedPath.h"
#include "fileio/FileBytes.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/VtkCollections.h"
#include "series/StepTimeValue.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace qv {
namespace fs = std::filesystem;

std::size_t SeriesListing::usableSteps() const {
  return static_cast<std::size_t>(std::count_if(
      steps.begin(), steps.end(), [](const SeriesStep& s) { return s.problem.empty(); }));
}

bool isSeriesListingExtension(const std::string& extension) {
  return extension == "pvd" || extension == "series";
}

namespace {

std::string readListing(const std::string& path) {
  try {
    return readListingFile(path, kMaxSeriesListingBytes, "a series listing");
  } catch (const FileError& e) {
    throw MeshLoadError(e.file(), e.problem());
  }
}

SeriesStep resolvedStep(const std::string& listing, const std::string& written, double time) {
  SeriesStep s;
  s.time = time;
  try {
    s.file = resolveContainedPath(listing, written);
  } catch (const ContainedPathError& e) {
    s.file = written;
    s.problem = printableText(e.what());
  }
  return s;
}

std::string timeText(double t) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << t;
  return out.str();
}

std::string fileName(const std::string& path) {
  return fs::path(path).filename().string();
}

// Sorted by time (stable: the file's order among equal times), the later
// of equal times dropped; what was done goes to the warnings.
void settleTimes(SeriesListing& l) {
  const bool sorted =
      std::is_sorted(l.steps.begin(), l.steps.end(),
                     [](const SeriesStep& a, const SeriesStep& b) { return a.time < b.time; });
  if (!sorted) {
    std::stable_sort(l.steps.begin(), l.steps.end(),
                     [](const SeriesStep& a, const SeriesStep& b) { return a.time < b.time; });
    l.warnings.push_back("its steps are not in time order; they are shown sorted by time");
  }
  std::vector<SeriesStep> kept;
  kept.reserve(l.steps.size());
  for (SeriesStep& s : l.steps) {
    if (!kept.empty() && kept.back().time == s.time) {
      l.warnings.push_back("'" + printableText(fileName(s.file)) + "' has time " +
                           timeText(s.time) + ", as '" + printableText(fileName(kept.back().file)) +
                           "' before it; it is left out");
      continue;
    }
    kept.push_back(std::move(s));
  }
  l.steps = std::move(kept);
}

void checkUsable(const std::string& path, const SeriesListing& l) {
  if (l.usableSteps() > 0) {
    return;
  }
  const std::string first = l.steps.empty() ? "it lists no step" : l.steps.front().problem;
  throw MeshLoadError(path, "no step of the series can be loaded (" + first + ")");
}

std::vector<SeriesListing> collectionListings(const std::string& path, const std::string& bytes) {
  std::vector<VtkCollectionDataSet> sets;
  try {
    sets = parseVtkCollection(bytes);
  } catch (const MeshFormatError& e) {
    throw MeshLoadError(path, e.what());
  }
  std::vector<SeriesListing> out;
  std::map<std::string, std::size_t> byPart;
  for (const VtkCollectionDataSet& d : sets) {
    auto [it, fresh] = byPart.emplace(d.part, out.size());
    if (fresh) {
      out.emplace_back();
      out.back().kind = SeriesListing::Kind::Collection;
      out.back().source = path;
      out.back().part = d.part;
    }
    out[it->second].steps.push_back(resolvedStep(path, d.file, d.timestep));
  }
  if (out.size() == 1) {
    out.front().part.clear(); // one part: the object is the collection
  }
  return out;
}

SeriesListing fileSeriesListing(const std::string& path, const std::string& bytes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw MeshLoadError(path, "is not JSON: " + printableText(e.what()));
  }
  auto bad = [&](const std::string& what) {
    throw MeshLoadError(path, what);
  };
  if (!j.is_object()) {
    bad("is not a file-series object ({\"file-series-version\": ..., \"files\": [...]})");
  }
  const auto version = j.find("file-series-version");
  if (version == j.end() || !version->is_string() || version->get<std::string>() != "1.0") {
    bad("has no \"file-series-version\": \"1.0\" (the version ParaView writes and reads)");
  }
  const auto files = j.find("files");
  if (files == j.end() || !files->is_array()) {
    bad("has no \"files\" array");
  }
  if (files->size() > kMaxCollectionEntries) {
    bad("lists more than " + std::to_string(kMaxCollectionEntries) + " files");
  }
  SeriesListing l;
  l.kind = SeriesListing::Kind::FileSeries;
  l.source = path;
  for (std::size_t i = 0; i < files->size(); ++i) {
    const nlohmann::json& f = (*files)[i];
    const std::string where = "file " + std::to_string(i + 1) + " of \"files\"";
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string() ||
        f["name"].get<std::string>().empty()) {
      bad(where + " has no \"name\" string");
    }
    if (!f.contains("time") || !f["time"].is_number() || !std::isfinite(f["time"].get<double>())) {
      bad(where + " ('" + printableText(f["name"].get<std::string>()) +
          "') has no finite \"time\" number");
    }
    l.steps.push_back(resolvedStep(path, f["name"].get<std::string>(), f["time"].get<double>()));
  }
  return l;
}

// A file name split around its last run of digits: "run_" "0007" ".vtu".
struct NumberedName {
  std::string prefix, digits, suffix;
};

std::optional<NumberedName> splitNumber(const std::string& name) {
  const std::size_t last = name.find_last_of("0123456789");
  if (last == std::string::npos) {
    return std::nullopt;
  }
  std::size_t first = last;
  while (first > 0 && std::isdigit(static_cast<unsigned char>(name[first - 1])) != 0) {
    --first;
  }
  if (last + 1 - first > 18) {
    return std::nullopt; // a hash or a date, not a step number
  }
  return NumberedName{name.substr(0, first), name.substr(first, last + 1 - first),
                      name.substr(last + 1)};
}

// Times: every step's TimeValue when each has one, else the positions.
void numberTimes(SeriesListing& l) {
  std::vector<double> values;
  for (const SeriesStep& s : l.steps) {
    const std::optional<double> v = stepTimeValue(s.file);
    if (!v) {
      break;
    }
    values.push_back(*v);
  }
  const bool fromFiles = values.size() == l.steps.size();
  for (std::size_t i = 0; i < l.steps.size(); ++i) {
    l.steps[i].time = fromFiles ? values[i] : static_cast<double>(i);
  }
  if (fromFiles) {
    settleTimes(l);
  }
}

// The numbered siblings of `path`, by number (a file that is not there
// included, so a listing of one always holds it).
std::vector<std::string> siblings(const std::string& path) {
  const fs::path p = fs::absolute(path).lexically_normal();
  const std::optional<NumberedName> self = splitNumber(p.filename().string());
  if (!self) {
    return {p.string()};
  }
  std::vector<std::pair<unsigned long long, std::string>> found;
  std::error_code ec;
  for (fs::directory_iterator it(p.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::optional<NumberedName> n = splitNumber(name);
    if (n && n->prefix == self->prefix && n->suffix == self->suffix && it->is_regular_file(ec)) {
      found.emplace_back(std::stoull(n->digits), it->path().string());
    }
    if (found.size() > kMaxCollectionEntries) {
      break; // a folder of a million numbered files is not opened as one object
    }
  }
  if (std::none_of(found.begin(), found.end(), [&](const auto& f) { return f.second == p; })) {
    found.emplace_back(std::stoull(self->digits), p.string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  out.reserve(found.size());
  for (auto& f : found) {
    out.push_back(std::move(f.second));
  }
  return out;
}

} // namespace

std::vector<SeriesListing> seriesInFile(const std::string& path) {
  const std::string bytes = readListing(path);
  std::vector<SeriesListing> out = meshExtension(path) == "pvd"
                                       ? collectionListings(path, bytes)
                                       : std::vector<SeriesListing>{fileSeriesListing(path, bytes)};
  for (SeriesListing& l : out) {
    settleTimes(l);
    checkUsable(path, l);
  }
  return out;
}

std::optional<SeriesListing> numberedSeries(const std::string& path) {
  std::vector<std::string> files = siblings(path);
  if (files.size() < 2) {
    return std::nullopt;
  }
  SeriesListing l;
  l.kind = SeriesListing::Kind::Numbered;
  l.source = files.front();
  for (std::string& f : files) {
    l.steps.push_back(SeriesStep{std::move(f), 0.0, ""});
  }
  numberTimes(l);
  return l;
}

std::optional<NumberedPlace> numberedPlace(const std::string& path) {
  const std::vector<std::string> files = siblings(path);
  if (files.size() < 2) {
    return std::nullopt;
  }
  const std::string self = fs::absolute(path).lexically_normal().string();
  const auto it = std::find(files.begin(), files.end(), self);
  return NumberedPlace{static_cast<std::size_t>(it - files.begin()), files.size()};
}

SeriesListing seriesOfFiles(const std::vector<std::string>& files) {
  if (files.empty()) {
    throw std::invalid_argument("seriesOfFiles: no file");
  }
  for (const std::string& f : files) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) {
      throw MeshLoadError(f, fs::exists(f, ec) ? "is not a regular file" : "no such file");
    }
  }
  if (files.size() == 1) {
    if (std::optional<SeriesListing> l = numberedSeries(files.front())) {
      return *l;
    }
  }
  SeriesListing l;
  l.kind = SeriesListing::Kind::Files;
  std::vector<std::pair<unsigned long long, std::string>> numbered;
  std::optional<NumberedName> pattern;
  bool onePattern = true;
  for (const std::string& f : files) {
    const std::string abs = fs::absolute(f).lexically_normal().string();
    const std::optional<NumberedName> n = splitNumber(fs::path(abs).filename().string());
    if (!pattern && n) {
      pattern = n;
    }
    onePattern = onePattern && n && n->prefix == pattern->prefix && n->suffix == pattern->suffix;
    numbered.emplace_back(n ? std::stoull(n->digits) : 0, abs);
  }
  if (onePattern) {
    std::stable_sort(numbered.begin(), numbered.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  for (auto& n : numbered) {
    l.steps.push_back(SeriesStep{std::move(n.second), 0.0, ""});
  }
  l.source = l.steps.front().file;
  numberTimes(l);
  return l;
}

std::size_t stepAtTime(const std::vector<SeriesStep>& steps, double t) {
  const auto it = std::upper_bound(steps.begin(), steps.end(), t,
                                   [](double v, const SeriesStep& s) { return v < s.time; });
  return it == steps.begin() ? 0 : static_cast<std::size_t>(it - steps.begin()) - 1;
}

std::size_t stepAtTime(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  return it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
}

} // namespace qv
