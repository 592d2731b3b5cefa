// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkCollections.h"

#include "fileio/FileError.h"
#include "meshio/formats/VtkMessageCapture.h"
#include "meshio/formats/VtkPrecheck.h"
#include "meshio/formats/VtkXmlElements.h"

#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <charconv>
#include <cmath>
#include <sstream>

namespace qv {
namespace {

// The parsed tree of a small XML file; `parser` owns it.
vtkXMLDataElement* parseRoot(vtkXMLDataParser* parser, std::string_view bytes) {
  checkXmlNesting(bytes);
  VtkMessageCapture messages;
  messages.watch(parser);
  std::istringstream in{std::string(bytes)};
  parser->SetStream(&in);
  if (parser->Parse() == 0 || parser->GetRootElement() == nullptr) {
    broken("the XML does not parse" + (messages.failed() ? ": " + messages.error() : ""));
  }
  return parser->GetRootElement();
}

// What a name may be in an object's name: one printable line.
std::string cleanName(const char* name) {
  std::string out;
  for (const char* c = name; *c != '\0'; ++c) {
    out += static_cast<unsigned char>(*c) < 0x20 ? ' ' : *c;
  }
  return out;
}

std::string blockName(vtkXMLDataElement* e, int position) {
  const char* name = e->GetAttribute("name");
  if (name != nullptr && name[0] != '\0') {
    return cleanName(name);
  }
  const char* index = e->GetAttribute("index");
  return "block " + (index != nullptr ? cleanName(index) : std::to_string(position));
}

void collectLeaves(vtkXMLDataElement* block, const std::string& prefix,
                   std::vector<VtkBlockLeaf>& out) {
  for (int i = 0; i < block->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = block->GetNestedElement(i);
    const std::string path = prefix + blockName(e, i);
    if (named(e, "Block") || named(e, "Piece")) {
      collectLeaves(e, path + "/", out);
    } else if (named(e, "DataSet")) {
      const char* file = e->GetAttribute("file");
      if (file == nullptr || file[0] == '\0') {
        continue; // an empty block, as VTK writes one
      }
      if (out.size() == kMaxCollectionEntries) {
        broken("it names more than " + std::to_string(kMaxCollectionEntries) + " datasets");
      }
      out.push_back({path, file});
    }
  }
}

} // namespace

std::vector<VtkBlockLeaf> parseVtkMultiBlock(std::string_view bytes) {
  auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
  vtkXMLDataElement* blocks =
      datasetElement(parseRoot(parser, bytes), "vtkMultiBlockDataSet", "vtm");
  std::vector<VtkBlockLeaf> out;
  collectLeaves(blocks, "", out);
  if (out.empty()) {
    broken("its blocks name no dataset file");
  }
  return out;
}

std::vector<VtkCollectionDataSet> parseVtkCollection(std::string_view bytes) {
  auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
  vtkXMLDataElement* collection = datasetElement(parseRoot(parser, bytes), "Collection", "pvd");
  std::vector<VtkCollectionDataSet> out;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    const char* file = named(e, "DataSet") ? e->GetAttribute("file") : nullptr;
    if (file == nullptr || file[0] == '\0') {
      continue;
    }
    if (out.size() == kMaxCollectionEntries) {
      broken("it names more than " + std::to_string(kMaxCollectionEntries) + " datasets");
    }
    VtkCollectionDataSet d;
    d.file = file;
    if (const char* part = e->GetAttribute("part")) {
      d.part = printableText(part);
    }
    if (const char* t = e->GetAttribute("timestep")) {
      // from_chars: a user's locale must not make "0.5" unreadable.
      const std::string_view text(t);
      const std::size_t first = text.find_first_not_of(" \t");
      const std::size_t last = text.find_last_not_of(" \t");
      const char* begin = t + (first == std::string_view::npos ? text.size() : first);
      const char* end = t + (last == std::string_view::npos ? 0 : last + 1);
      const auto [ptr, ec] = std::from_chars(begin, end, d.timestep);
      if (begin >= end || ec != std::errc() || ptr != end || !std::isfinite(d.timestep)) {
        broken("DataSet '" + printableText(file) + "' has timestep '" + printableText(t) +
               "', which is not a finite number");
      }
    }
    out.push_back(std::move(d));
  }
  if (out.empty()) {
    broken("its <Collection> names no dataset file");
  }
  return out;
}

std::string vtkPieceExtension(const std::string& ext) {
  for (const char* e : {"pvtu", "pvtp", "pvts", "pvti", "pvtr"}) {
    if (ext == e) {
      return ext.substr(1);
    }
  }
  return {};
}

std::vector<std::string> parseVtkParallelHeader(std::string_view bytes, const std::string& ext) {
  const std::string serial = vtkPieceExtension(ext);
  const char* type = serial == "vtp"   ? "PPolyData"
                     : serial == "vts" ? "PStructuredGrid"
                     : serial == "vti" ? "PImageData"
                     : serial == "vtr" ? "PRectilinearGrid"
                                       : "PUnstructuredGrid";
  auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
  vtkXMLDataElement* data = datasetElement(parseRoot(parser, bytes), type, ext);
  std::vector<std::string> sources;
  for (int i = 0; i < data->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* piece = data->GetNestedElement(i);
    if (!named(piece, "Piece")) {
      continue;
    }
    const char* source = piece->GetAttribute("Source");
    if (source == nullptr || source[0] == '\0') {
      broken("Piece " + std::to_string(sources.size()) + " names no Source file");
    }
    if (sources.size() == kMaxCollectionEntries) {
      broken("it names more than " + std::to_string(kMaxCollectionEntries) + " pieces");
    }
    sources.emplace_back(source);
  }
  if (sources.empty()) {
    broken(std::string("<") + type + "> holds no <Piece>");
  }
  return sources;
}

} // namespace qv
