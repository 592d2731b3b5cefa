// SPDX-License-Identifier: BSD-3-Clause
// Writes quatview's desktop entry and MIME definitions from their templates
// and the format table (meshio/MeshFormats.h), so the types the desktop
// offers quatview are the formats it reads:
//   make_desktop_files quatview.desktop.in quatview-mime.xml.in OUT_DIR
// writes OUT_DIR/quatview.desktop and OUT_DIR/quatview.xml.
#include "meshio/MeshFormats.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(path + ": cannot be read");
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeAll(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) {
    throw std::runtime_error(path + ": cannot be written");
  }
}

std::string replaced(std::string text, const std::string& marker, const std::string& with) {
  const std::size_t at = text.rfind(marker); // the last: a comment above may name it
  if (at == std::string::npos) {
    throw std::runtime_error("the template has no " + marker);
  }
  return text.replace(at, marker.size(), with);
}

// XML text: the magic strings hold '<' and '"'.
std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    out += c == '<'   ? "&lt;"
           : c == '>' ? "&gt;"
           : c == '&' ? "&amp;"
           : c == '"' ? "&quot;"
                      : std::string(1, c);
  }
  return out;
}

std::string definition(const qv::MeshFormat& f) {
  std::string s = "  <mime-type type=\"" + std::string(f.mime) + "\">\n";
  s += "    <comment>" + escaped(f.name) + "</comment>\n";
  if (*f.subClassOf) {
    s += "    <sub-class-of type=\"" + std::string(f.subClassOf) + "\"/>\n";
  }
  s += "    <generic-icon name=\"image-x-generic\"/>\n";
  s += "    <glob pattern=\"*." + std::string(f.extension) + "\"/>\n";
  if (*f.magic) {
    s += "    <magic priority=\"50\">\n      <match type=\"string\" value=\"" + escaped(f.magic) +
         "\" offset=\"" + f.magicOffset + "\"/>\n    </magic>\n";
  }
  return s + "  </mime-type>\n";
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: make_desktop_files DESKTOP_TEMPLATE MIME_TEMPLATE OUT_DIR\n";
    return 2;
  }
  try {
    std::string types, definitions;
    for (const qv::MeshFormat& f : qv::meshFormats()) {
      types += std::string(f.mime) + ";";
      if (f.defineMime) {
        definitions += definition(f);
      }
    }
    const std::string out = argv[3];
    writeAll(out + "/quatview.desktop", replaced(readAll(argv[1]), "@MIME_TYPES@", types));
    writeAll(out + "/quatview.xml", replaced(readAll(argv[2]), "@FORMAT_TYPES@", definitions));
  } catch (const std::exception& e) {
    std::cerr << "make_desktop_files: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
