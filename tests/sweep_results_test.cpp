// A sweep's file and its result rows (app/distributed): what a rerun relies
// on to skip finished jobs and to redo the rest.
#include "app/distributed/sweep_results.h"

#include <gtest/gtest.h>

#include "app/distributed/sweep_file.h"
#include "tests/test_scenes.h"
#include "tracer/base/error.h"

namespace tracelab {
namespace {

TEST(SweepFile, AJobIsKnownByItsTextWhateverItsSpacing) {
  const SweepJob a = sweep_job(1, "scene.obj  --spp 4\t--k 2 ");
  const SweepJob b = sweep_job(7, " scene.obj --spp 4 --k 2");
  EXPECT_EQ(a.text, "scene.obj --spp 4 --k 2");
  EXPECT_EQ(a.id, b.id);
  EXPECT_NE(a.id, sweep_job(1, "scene.obj --spp 8 --k 2").id);
  EXPECT_EQ(a.id.size(), 16u);
}

TEST(SweepFile, SkipsCommentsBlankLinesAndRepeatedJobs) {
  tracer::tests::TempDir dir;
  const std::string path =
      dir.write("jobs.sweep",
                "# a comment\n\na.obj --spp 2\r\n  # indented comment\nb.obj\na.obj  --spp 2\n");
  const std::vector<SweepJob> jobs = read_sweep_file(path);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].line, 3);
  EXPECT_EQ(jobs[0].text, "a.obj --spp 2");
  EXPECT_EQ(jobs[1].line, 5);
}

TEST(SweepFile, EmptyBinaryMissingAndFolderAreInputErrors) {
  tracer::tests::TempDir dir;
  EXPECT_THROW(read_sweep_file(dir.write("empty.sweep", "# nothing\n\n")), tracer::InputError);
  EXPECT_THROW(read_sweep_file(dir.write("binary.sweep", std::string("a.obj\0b", 7))),
               tracer::InputError);
  EXPECT_THROW(read_sweep_file(dir.file("missing.sweep")), tracer::InputError);
  EXPECT_THROW(read_sweep_file(dir.path().string()), tracer::InputError);
}

TEST(SweepRow, RoundTripsThroughItsFileAndARerunReadsOnlyDoneRows) {
  tracer::tests::TempDir dir;
  const SweepJob job = sweep_job(4, "a.obj --spp 2");
  SweepRow row;
  row.job_id = job.id;
  row.line = job.line;
  row.job = job.text;
  row.status = JobStatus::done;
  row.rank = 2;
  row.scene = "a\tb";  // a tab cannot split a field
  row.width = 64;
  row.best_ms = 1.25;
  row.measured_error = true;
  row.rmse = 0.0123;
  const std::string folder = dir.file("results");
  prepare_results_folder(folder);
  write_row(folder, row);
  const std::optional<SweepRow> back = read_done_row(folder, job);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->rank, 2);
  EXPECT_EQ(back->scene, "a b");
  EXPECT_EQ(back->width, 64);
  EXPECT_EQ(back->best_ms, 1.25);
  EXPECT_EQ(back->rmse, 0.0123);
  row.status = JobStatus::failed;  // a failed job runs again
  write_row(folder, row);
  EXPECT_FALSE(read_done_row(folder, job));
  dir.write("results/" + job.id + ".row", "garbage\n");
  EXPECT_FALSE(read_done_row(folder, job));
  EXPECT_FALSE(decode_row(encode_row(row).substr(0, 40)));
}

TEST(SweepRow, AResultsFolderThatIsAFileIsAnInputError) {
  tracer::tests::TempDir dir;
  EXPECT_THROW(prepare_results_folder(dir.write("file", "x")), tracer::InputError);
}

TEST(SweepTable, ListsEveryJobWithItsRowOrError) {
  SweepRow done;
  done.line = 1;
  done.job = "a.obj";
  done.status = JobStatus::done;
  SweepRow failed;
  failed.line = 2;
  failed.job = "b.obj | x";
  failed.status = JobStatus::failed;
  failed.error = "b.obj: cannot open";
  SweepRow lost;
  lost.line = 3;
  lost.job = "c.obj";
  lost.error = "rank 1 went silent";
  const std::string table = markdown_table({done, failed, lost});
  EXPECT_NE(table.find("| 1 | `a.obj` | done |"), std::string::npos);
  EXPECT_NE(table.find("| 2 | `b.obj / x` | failed |"), std::string::npos);
  EXPECT_NE(table.find("b.obj: cannot open"), std::string::npos);
  EXPECT_NE(table.find("| 3 | `c.obj` | not done |"), std::string::npos);
  const std::string csv = csv_table({done, failed, lost});
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\"b.obj | x\",failed"), std::string::npos);
}

}  // namespace
}  // namespace tracelab
