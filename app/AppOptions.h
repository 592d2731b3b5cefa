#pragma once
// What the command line asked for. Parsed without a QApplication so that
// --help, --version and --info work with no display.
#include <QSize>
#include <QString>
#include <QStringList>

namespace qv {

struct AppOptions {
  QStringList files;
  bool showHelp = false;
  bool showVersion = false;
  QString helpText;
  QString error; // non-empty: a bad option; print it and exit non-zero
};

AppOptions parseCommandLine(const QStringList& arguments);

} // namespace qv
