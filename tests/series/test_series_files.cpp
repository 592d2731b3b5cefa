// SPDX-License-Identifier: BSD-3-Clause
// Which files make a time series and at which times (data/series/SeriesFiles.h,
// StepTimeValue.h), on files VTK's writers made.
#include "BatchHarness.h"
#include "SeriesFixture.h"
#include "meshio/MeshLoadError.h"
#include "series/SeriesFiles.h"
#include "series/StepTimeValue.h"

#include <filesystem>
#include <gtest/gtest.h>

using namespace qv;
using namespace qvtest;
namespace fs = std::filesystem;

namespace {

std::string loadError(const std::string& path) {
  try {
    seriesInFile(path);
  } catch (const MeshLoadError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(SeriesFiles, APvdListsItsPartsAsSeriesInTimeOrder) {
  TempDir dir;
  fs::create_directory(dir.file("data"));
  const std::vector<double> times = {0.0, 0.5, 1.0};
  for (int k = 0; k < 3; ++k) {
    writeStep(dir.file("data/fluid_" + std::to_string(k) + ".vtp"), k, times[k]);
    writeStep(dir.file("data/wall_" + std::to_string(k) + ".vtp"), k, times[k]);
  }
  // Written out of order, as a restarted run appends: ParaView sorts them.
  writeFile(dir.file("case.pvd"),
            pvdText({"data/fluid_2.vtp", "data/wall_2.vtp", "data/fluid_0.vtp", "data/wall_0.vtp",
                     "data/fluid_1.vtp", "data/wall_1.vtp"},
                    {1.0, 1.0, 0.0, 0.0, 0.5, 0.5}, {"0", "1", "0", "1", "0", "1"}));
  const std::vector<SeriesListing> parts = seriesInFile(dir.file("case.pvd"));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].part, "0");
  EXPECT_EQ(parts[1].part, "1");
  ASSERT_EQ(parts[0].steps.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(parts[0].steps[k].time, times[k]);
    EXPECT_EQ(parts[0].steps[k].file, dir.file("data/fluid_" + std::to_string(k) + ".vtp"));
    EXPECT_EQ(parts[1].steps[k].file, dir.file("data/wall_" + std::to_string(k) + ".vtp"));
    EXPECT_TRUE(parts[0].steps[k].problem.empty());
  }
  ASSERT_EQ(parts[0].warnings.size(), 1u);
  EXPECT_NE(parts[0].warnings[0].find("not in time order"), std::string::npos);
}

TEST(SeriesFiles, AFileSeriesJsonListsItsSteps) {
  TempDir dir;
  writeStep(dir.file("a.vtp"), 0, 0.0);
  writeStep(dir.file("b.vtp"), 1, 2.5);
  writeFile(dir.file("run.vtp.series"), seriesText({"a.vtp", "b.vtp"}, {0.0, 2.5}));
  const auto l = seriesInFile(dir.file("run.vtp.series"));
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].kind, SeriesListing::Kind::FileSeries);
  ASSERT_EQ(l[0].steps.size(), 2u);
  EXPECT_EQ(l[0].steps[1].time, 2.5);
  EXPECT_EQ(l[0].steps[1].file, dir.file("b.vtp"));
  EXPECT_TRUE(l[0].warnings.empty());
}

TEST(SeriesFiles, NumberedFilesGroupAsParaViewGroupsThem) {
  TempDir dir;
  const auto files = writeNumbered(dir.path().string(), {0.0, 0.0, 0.0, 0.0, 0.0});
  writeStep(dir.file("other_0001.vtp"), 0, 0.0); // another prefix
  writeStep(dir.file("run_0001.vtu.bak"), 0, 0.0);
  fs::rename(dir.file("run_0001.vtu.bak"), dir.file("run_0009.vtu")); // another extension
  const auto l = numberedSeries(dir.file("run_0003.vtp"));
  ASSERT_TRUE(l);
  EXPECT_EQ(l->kind, SeriesListing::Kind::Numbered);
  ASSERT_EQ(l->steps.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(l->steps[k].file, files[k]);
    EXPECT_EQ(l->steps[k].time, static_cast<double>(k)); // no TimeValue: the index
  }
  const auto place = numberedPlace(dir.file("run_0003.vtp"));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->index, 3u);
  EXPECT_EQ(place->count, 5u);
  EXPECT_FALSE(numberedSeries(dir.file("other_0001.vtp"))); // alone
}

TEST(SeriesFiles, NumberedFilesTakeTheTimeValueTheyCarry) {
  TempDir dir;
  writeNumbered(dir.path().string(), {0.0, 0.125, 0.75}, true);
  const auto l = numberedSeries(dir.file("run_0000.vtp"));
  ASSERT_TRUE(l);
  ASSERT_EQ(l->steps.size(), 3u);
  EXPECT_EQ(l->steps[1].time, 0.125);
  EXPECT_EQ(l->steps[2].time, 0.75);
}

TEST(SeriesFiles, TheTimeValueIsReadFromEveryWayVtkWritesIt) {
  TempDir dir;
  const std::pair<StepWriter, const char*> writers[] = {{StepWriter::XmlAppended, "a.vtp"},
                                                        {StepWriter::XmlAscii, "b.vtp"},
                                                        {StepWriter::XmlBinaryInline, "c.vtp"},
                                                        {StepWriter::Legacy, "d.vtk"},
                                                        {StepWriter::LegacyBinary, "e.vtk"}};
  for (const auto& [writer, name] : writers) {
    writeStep(dir.file(name), 1, 0.3125, writer, true);
    EXPECT_EQ(stepTimeValue(dir.file(name)), 0.3125) << name;
    writeStep(dir.file(name), 1, 0.3125, writer, false);
    EXPECT_FALSE(stepTimeValue(dir.file(name))) << name << " has no TimeValue";
  }
}

TEST(SeriesFiles, StepsWithTheSameTimeKeepTheFirst) {
  TempDir dir;
  writeStep(dir.file("a.vtp"), 0, 0.0);
  writeStep(dir.file("b.vtp"), 0, 0.0);
  writeStep(dir.file("c.vtp"), 0, 0.0);
  writeFile(dir.file("r.pvd"), pvdText({"a.vtp", "b.vtp", "c.vtp"}, {0.0, 1.0, 1.0}));
  const auto l = seriesInFile(dir.file("r.pvd"));
  ASSERT_EQ(l[0].steps.size(), 2u);
  EXPECT_EQ(l[0].steps[1].file, dir.file("b.vtp"));
  ASSERT_EQ(l[0].warnings.size(), 1u);
  EXPECT_NE(l[0].warnings[0].find("'c.vtp' has time 1, as 'b.vtp' before it; it is left out"),
            std::string::npos)
      << l[0].warnings[0];
}

TEST(SeriesFiles, MissingStepsAndStepsOutsideTheFolderStayListedWithTheirProblem) {
  TempDir dir;
  fs::create_directory(dir.file("case"));
  writeStep(dir.file("case/a.vtp"), 0, 0.0);
  writeStep(dir.file("secret.vtp"), 0, 0.0);
  writeFile(dir.file("case/r.pvd"),
            pvdText({"a.vtp", "gone.vtp", "../secret.vtp"}, {0.0, 1.0, 2.0}));
  const auto l = seriesInFile(dir.file("case/r.pvd"));
  ASSERT_EQ(l[0].steps.size(), 3u);
  EXPECT_EQ(l[0].usableSteps(), 1u);
  EXPECT_NE(l[0].steps[1].problem.find("does not exist"), std::string::npos)
      << l[0].steps[1].problem;
  EXPECT_NE(l[0].steps[2].problem.find("outside its folder"), std::string::npos)
      << l[0].steps[2].problem;
}

TEST(SeriesFiles, BadListingsAreRefusedNamingTheFileAndTheProblem) {
  TempDir dir;
  writeStep(dir.file("a.vtp"), 0, 0.0);
  const std::pair<std::string, std::string> cases[] = {
      {"{not json", "is not JSON"},
      {"{\"file-series-version\": \"2.0\", \"files\": []}", "file-series-version"},
      {"{\"file-series-version\": \"1.0\"}", "has no \"files\" array"},
      {"{\"file-series-version\": \"1.0\", \"files\": [{\"name\": \"a.vtp\"}]}",
       "has no finite \"time\""},
      {"{\"file-series-version\": \"1.0\", \"files\": [{\"time\": 1}]}", "has no \"name\""},
      {"{\"file-series-version\": \"1.0\", \"files\": []}", "no step of the series"},
      {"{\"file-series-version\": \"1.0\", \"files\": [{\"name\": \"x.vtp\", \"time\": 0}]}",
       "no step of the series can be loaded"},
  };
  for (const auto& [text, phrase] : cases) {
    writeFile(dir.file("r.vtp.series"), text);
    const std::string e = loadError(dir.file("r.vtp.series"));
    EXPECT_NE(e.find(dir.file("r.vtp.series")), std::string::npos) << e;
    EXPECT_NE(e.find(phrase), std::string::npos) << text << " -> " << e;
  }
  writeFile(dir.file("r.pvd"),
            pvdText({"a.vtp"}, {0.0})
                .replace(pvdText({"a.vtp"}, {0.0}).find("timestep=\"") + 10, 8, "abc"));
  EXPECT_NE(loadError(dir.file("r.pvd")).find("which is not a finite number"), std::string::npos)
      << loadError(dir.file("r.pvd"));
  writeFile(dir.file("r.pvd"), "<VTKFile type=\"PolyData\"><PolyData/></VTKFile>");
  EXPECT_NE(loadError(dir.file("r.pvd")).find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(loadError(dir.file("none.pvd")).find("no such file"), std::string::npos);
}

TEST(SeriesFiles, TheStepAtATimeIsTheLastAtOrBeforeIt) {
  const std::vector<SeriesStep> steps = {{"a", 0.0, ""}, {"b", 1.0, ""}, {"c", 2.0, ""}};
  EXPECT_EQ(stepAtTime(steps, -5.0), 0u);
  EXPECT_EQ(stepAtTime(steps, 0.0), 0u);
  EXPECT_EQ(stepAtTime(steps, 0.99), 0u);
  EXPECT_EQ(stepAtTime(steps, 1.0), 1u);
  EXPECT_EQ(stepAtTime(steps, 7.0), 2u);
}

TEST(SeriesFiles, FilesGivenOneByOneAreSortedByTheirNumbers) {
  TempDir dir;
  const auto files = writeNumbered(dir.path().string(), {0, 0, 0, 0});
  const SeriesListing l = seriesOfFiles({files[2], files[0], files[3]});
  ASSERT_EQ(l.steps.size(), 3u);
  EXPECT_EQ(l.steps[0].file, files[0]);
  EXPECT_EQ(l.steps[1].file, files[2]);
  EXPECT_EQ(l.steps[2].file, files[3]);
  EXPECT_EQ(seriesOfFiles({files[1]}).steps.size(), 4u); // one file: its numbered series
  EXPECT_THROW(seriesOfFiles({dir.file("missing_0001.vtp")}), MeshLoadError);
}
