// The campaign database: schema, identity check, idempotent keyed writes, the writer thread,
// crash safety under SIGKILL, and storage errors (db/).

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <filesystem>
#include <thread>

#include "seaway/db/campaign_store.hpp"
#include "seaway/db/writer.hpp"
#include "seaway/kernels/error.hpp"

using namespace seaway;
using namespace seaway::db;
namespace fs = std::filesystem;

namespace {

class DbTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("seaway_db_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name = "c.db") const { return (dir_ / name).string(); }
  fs::path dir_;
};

CampaignRow campaign(const std::string& hash = "abc123") {
  return {"test", "[seas]\nhs = 4\n", hash, "0.1.0", 7};
}

std::vector<ConditionRow> conditions(int count, int realizations) {
  std::vector<ConditionRow> out;
  for (int c = 0; c < count; ++c)
    out.push_back({c, 1.0 + c, 8.0, 6.0, 180.0, 5.0, 1.0 / count, "jonswap", realizations});
  return out;
}

RealizationRecord record(std::int64_t condition, std::int64_t realization) {
  RealizationRecord r;
  r.condition_id = condition;
  r.realization_index = realization;
  r.wall_time_s = 0.25;
  r.host = "test";
  r.replay_command = "seaway run c.toml --only " + std::to_string(condition) + ":" + std::to_string(realization);
  for (const char* response : {"heave", "vbm_mid"}) {
    r.statistics.push_back({response, 1.5 + static_cast<double>(realization), -1.4, 0.01, 0.5, 0.1, 3.1, 120, 1e-4});
    for (int bin = 0; bin < 3; ++bin)
      r.histogram.push_back({response, bin, 0, bin * 1.0, bin + 1.0, -1.0, 1.0, 2.0 + bin});
  }
  return r;
}

}  // namespace

TEST_F(DbTest, CreatesSchemaInWalMode) {
  {
    CampaignStore store(path(), campaign(), OpenPolicy::resume);
    store.add_conditions(conditions(3, 4));
    EXPECT_EQ(store.count(RealizationStatus::pending), 12);
    EXPECT_EQ(store.campaign().input_hash, "abc123");
  }
  EXPECT_EQ(stored_schema_version(path()), schema_version);
  Connection reader(path(), OpenMode::read_only);
  auto mode = reader.prepare("PRAGMA journal_mode");
  mode.step();
  EXPECT_EQ(mode.column_text(0), "wal");
}

TEST_F(DbTest, RefusesAnotherCampaignUnlessForcedNew) {
  { CampaignStore store(path(), campaign("first"), OpenPolicy::resume); }
  try {
    CampaignStore store(path(), campaign("second"), OpenPolicy::resume);
    FAIL() << "no exception";
  } catch (const StorageError& error) {
    EXPECT_EQ(std::string(error.what()),
              path() +
                  ": the database belongs to another campaign (input hash first, this campaign second); use "
                  "--force-new to start a new one there");
    EXPECT_EQ(error.exit_code(), ExitCode::storage);
  }
  CampaignStore fresh(path(), campaign("second"), OpenPolicy::force_new);
  EXPECT_EQ(fresh.campaign().input_hash, "second");
}

TEST_F(DbTest, WritesAreKeyedAndNeverDuplicate) {
  CampaignStore store(path(), campaign(), OpenPolicy::resume);
  store.add_conditions(conditions(2, 3));
  store.add_conditions(conditions(2, 3));  // a restart adds the same conditions again
  EXPECT_EQ(store.count(RealizationStatus::pending), 6);
  store.write({record(0, 1), record(1, 2)});
  store.write({record(0, 1)});  // written again, e.g. a replay: replaces, does not duplicate
  EXPECT_EQ(store.count(RealizationStatus::done), 2);
  const auto pending = store.pending();
  ASSERT_EQ(pending.size(), 4u);
  EXPECT_EQ(pending.front(), (TaskKey{0, 0}));
  const auto back = store.read({0, 1});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->statistics.size(), 2u);
  EXPECT_EQ(back->histogram.size(), 6u);
  EXPECT_EQ(back->statistics[0].max, 2.5);
  EXPECT_EQ(back->replay_command, "seaway run c.toml --only 0:1");
}

TEST_F(DbTest, FailedRealizationIsARowWithItsReason) {
  CampaignStore store(path(), campaign(), OpenPolicy::resume);
  store.add_conditions(conditions(1, 2));
  RealizationRecord failed;
  failed.condition_id = 0;
  failed.realization_index = 1;
  failed.status = RealizationStatus::failed;
  failed.failure_reason = "roll angle diverged at t = 412.5 s";
  failed.replay_command = "seaway run c.toml --only 0:1";
  store.write({failed});
  EXPECT_EQ(store.count(RealizationStatus::failed), 1);
  EXPECT_EQ(store.read({0, 1})->failure_reason, "roll angle diverged at t = 412.5 s");
}

// Issue 14, defect 9: a response that never crosses zero (roll in a long-crested head sea) has no peaks, and a
// saved series may be empty; both are results, stored as zero-length blobs (not NULL, which the schema refuses)
// and read back empty, next to a response that has peaks.
TEST_F(DbTest, EmptyPeaksAndSeriesAreStoredAsEmptyNotAsAStorageError) {
  CampaignStore store(path(), campaign(), OpenPolicy::resume);
  store.add_conditions(conditions(1, 1));
  auto r = record(0, 0);
  r.statistics[1].upcrossings = 0;  // vbm_mid: no zero up-crossing, so no peak
  r.peaks = {{"heave", {0.5, 1.25}}, {"vbm_mid", {}}};
  r.series = {{"vbm_mid", 0.05, {}}};
  ASSERT_NO_THROW(store.write({r}));
  EXPECT_EQ(store.count(RealizationStatus::done), 1);
  const auto back = store.read({0, 0});
  ASSERT_TRUE(back);
  ASSERT_EQ(back->peaks.size(), 2u);
  EXPECT_EQ(back->peaks[0].peaks, (std::vector<double>{0.5, 1.25}));
  EXPECT_EQ(back->peaks[1].response, "vbm_mid");
  EXPECT_TRUE(back->peaks[1].peaks.empty());
  ASSERT_EQ(back->series.size(), 1u);
  EXPECT_TRUE(back->series[0].samples.empty());
  Connection check(path(), OpenMode::read_only);
  EXPECT_EQ(*check.scalar_int("SELECT length(peaks) FROM realization_peaks WHERE response = 'vbm_mid'"), 0);
}

TEST_F(DbTest, WriterThreadCommitsEverythingInBatches) {
  auto store = std::make_unique<CampaignStore>(path(), campaign(), OpenPolicy::resume);
  store->add_conditions(conditions(10, 100));
  {
    DbWriter writer(std::move(store), {16, std::chrono::milliseconds(50), 64});
    for (int c = 0; c < 10; ++c) {
      for (int r = 0; r < 100; ++r) writer.submit(record(c, r));
    }
    writer.close();
    EXPECT_EQ(writer.committed(), 1000u);
  }
  CampaignStore reopened(path(), campaign(), OpenPolicy::resume);
  EXPECT_EQ(reopened.count(RealizationStatus::done), 1000);
  EXPECT_TRUE(reopened.pending().empty());
}

TEST_F(DbTest, ReadersSeeCommittedRowsWhileTheWriterRuns) {
  auto store = std::make_unique<CampaignStore>(path(), campaign(), OpenPolicy::resume);
  store->add_conditions(conditions(1, 50));
  DbWriter writer(std::move(store), {5, std::chrono::milliseconds(10), 64});
  for (int r = 0; r < 20; ++r) writer.submit(record(0, r));
  Connection reader(path(), OpenMode::read_only);  // WAL: a reader does not block the writer
  std::int64_t seen = 0;
  for (int attempt = 0; attempt < 2000 && seen < 20; ++attempt) {  // up to 20 s on a loaded machine
    seen = *reader.scalar_int("SELECT count(*) FROM realizations WHERE status = 'done'");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(seen, 20);
  for (int r = 20; r < 50; ++r) writer.submit(record(0, r));
  writer.close();
  EXPECT_EQ(*reader.scalar_int("SELECT count(*) FROM realizations WHERE status = 'done'"), 50);
}

TEST_F(DbTest, SigkillLosesOnlyUncommittedWorkAndLeavesNoPartialRealization) {
  const std::string db = path();
  { CampaignStore(db, campaign(), OpenPolicy::resume).add_conditions(conditions(4, 500)); }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child writes forever in small batches until it is killed.
    auto store = std::make_unique<CampaignStore>(db, campaign(), OpenPolicy::resume);
    DbWriter writer(std::move(store), {7, std::chrono::milliseconds(5), 32});
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 500; ++r) writer.submit(record(c, r));
    }
    ::pause();
    ::_exit(0);
  }
  {
    Connection reader(db, OpenMode::read_only);
    for (int attempt = 0; attempt < 15000; ++attempt) {  // up to 30 s on a loaded machine
      if (*reader.scalar_int("SELECT count(*) FROM realizations WHERE status = 'done'") > 100) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  CampaignStore store(db, campaign(), OpenPolicy::resume);
  Connection check(db, OpenMode::read_only);
  {
    auto integrity = check.prepare("PRAGMA integrity_check");  // scoped: an open statement pins a snapshot
    integrity.step();
    EXPECT_EQ(integrity.column_text(0), "ok");
  }
  const auto done = store.count(RealizationStatus::done);
  EXPECT_GT(done, 100);
  // Every done realization has all its rows; no statistics exist for a realization not marked done.
  EXPECT_EQ(*check.scalar_int("SELECT count(*) FROM realization_statistics"), 2 * done);
  EXPECT_EQ(*check.scalar_int("SELECT count(*) FROM rainflow_histograms"), 6 * done);
  EXPECT_EQ(*check.scalar_int("SELECT count(*) FROM realization_statistics s JOIN realizations r USING "
                              "(condition_id, realization_index) WHERE r.status != 'done'"),
            0);
  // Resume: the pending list is exactly the complement, and finishing it gives every row once.
  const auto pending = store.pending();
  EXPECT_EQ(static_cast<std::int64_t>(pending.size()) + done, 2000);
  std::vector<RealizationRecord> rest;
  for (const auto& key : pending) rest.push_back(record(key.condition_id, key.realization_index));
  store.write(rest);
  EXPECT_EQ(store.count(RealizationStatus::done), 2000);
  EXPECT_EQ(*check.scalar_int("SELECT count(*) FROM realization_statistics"), 4000);
}

TEST_F(DbTest, UnwritablePathIsAStorageError) {
  const std::string bad = (dir_ / "no" / "such" / "dir" / "c.db").string();
  try {
    CampaignStore store(bad, campaign(), OpenPolicy::resume);
    FAIL() << "no exception";
  } catch (const StorageError& error) {
    EXPECT_EQ(std::string(error.what()), bad + ": cannot open the database: unable to open database file");
  }
}
