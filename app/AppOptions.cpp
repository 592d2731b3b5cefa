#include "AppOptions.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace qv {

AppOptions parseCommandLine(const QStringList& arguments) {
  AppOptions o;
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("quatview: a mesh inspector with a quaternion virtual trackball."));
  const QCommandLineOption help(QStringList{"h", "help"}, QStringLiteral("Show this help and exit."));
  const QCommandLineOption version(QStringList{"v", "version"}, QStringLiteral("Show the version and exit."));
  parser.addOption(help);
  parser.addOption(version);
  parser.addPositionalArgument(QStringLiteral("files"),
                               QStringLiteral("Mesh files to open (OBJ, OFF, PLY, STL, OM)."),
                               QStringLiteral("[FILE...]"));
  o.helpText = parser.helpText();
  if (!parser.parse(arguments)) {
    o.error = parser.errorText();
    return o;
  }
  o.showHelp = parser.isSet(help);
  o.showVersion = parser.isSet(version);
  o.files = parser.positionalArguments();
  return o;
}

} // namespace qv
