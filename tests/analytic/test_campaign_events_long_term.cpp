// Slamming and green water long term (issue 7 "Operability criteria" with the long-term results): the expected
// number of events per hour over sea states × headings and the probability per cycle weighted over the
// operational profile, from the Monte Carlo campaign of the strip modal model of examples/merchant_lewis.toml
// (L = 120 m, bow station x = 55 m), against
//  - the definition: Σ p_i r_i / Σ p_i of the per-condition rates r_i, and events over cycles;
//  - the spectral counterpart summed the same way, each condition's rate ν0 P from Ochi's (1964) closed form
//    P = exp(−T²/2m0 − v²/2m2) (green water exp(−F²/2m0)), Rice (1944): written out here from the relative
//    motion's m0, m2, ν0;
//  - the Monte Carlo value, which must agree with the spectral one within the reported bootstrap uncertainty.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "test_campaign_fixture.hpp"

namespace {

using seaway::test::run_cli;
using seaway::test::temp_db;

TEST(CampaignEventsLongTerm, SlamsPerHourOverTheProfileMatchTheirDefinitionAndOchisClosedForm) {
  const std::string text =
      "name = \"merchant-events\"\n[vessel]\nfile = \"" + std::string(SEAWAY_SOURCE_DIR) +
      "/examples/merchant_lewis.toml\"\n[seas]\n"
      "[[seas.states]]\nhs = 6.0\ntz = 9.0\nprobability = 0.3\n"
      "[[seas.states]]\nhs = 4.0\ntz = 8.0\nprobability = 0.7\n"
      "[headings]\nvalues = [135, 180]\nprobabilities = [1, 3]\n"
      "[simulation]\nduration = 630\ndt = 0.05\nramp = 20\ntransient = 30\nrealizations = 3\nseed = 11\n"
      "[responses]\noutputs = [\"relmot@55:0\"]\n[long_term]\nbootstrap = 60\npeak_model = \"rayleigh\"\n"
      "[[operability.criteria]]\noutput = \"relmot@55:0\"\nstatistic = \"slamming\"\nthreshold = 2.0\n"
      "velocity_threshold = 1.0\nlimit = 0.9\n"
      "[[operability.criteria]]\noutput = \"relmot@55:0\"\nstatistic = \"green_water\"\nthreshold = 3.0\nlimit = 0.9\n";
  const auto file = seaway::test::write_temp_file("merchant_events.toml", text);
  const auto db = temp_db("merchant_events");
  const auto run = run_cli("run " + file + " --db " + db + " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);

  struct Cell {
    double p, m0, m2, nu0;
    std::map<std::string, double> events, cycles, per_hour;  // per criterion
  };
  std::map<std::int64_t, Cell> cells;
  auto c = con.prepare(
      "SELECT condition_id, probability, m0, m2, nu0 FROM conditions JOIN spectral_references USING "
      "(condition_id) WHERE response = 'relmot@55:0'");
  while (c.step()) {
    cells[c.column_int(0)] = {
        c.column_double(1), c.column_double(2), c.column_double(3), c.column_double(4), {}, {}, {}};
  }
  ASSERT_EQ(cells.size(), 4u);
  const struct {
    std::string name;
    double a, v;
  } criteria[] = {{"criterion0:slamming:relmot@55:0", 2.0, 1.0}, {"criterion1:green_water:relmot@55:0", 3.0, 0.0}};
  auto s = con.prepare(
      "SELECT e.condition_id, sum(e.upcrossings), sum(r.upcrossings) FROM realization_statistics e JOIN "
      "realization_statistics r ON r.condition_id = e.condition_id AND r.realization_index = e.realization_index "
      "AND r.response = 'relmot@55:0' WHERE e.response = ?1 GROUP BY e.condition_id");
  auto h = con.prepare(
      "SELECT condition_id, value FROM condition_results WHERE response = ?1 AND quantity = 'events_per_hour'");
  for (const auto& k : criteria) {
    s.reset(), s.bind(1, k.name);
    while (s.step()) {
      cells.at(s.column_int(0)).events[k.name] = double(s.column_int(1));
      cells.at(s.column_int(0)).cycles[k.name] = double(s.column_int(2));
    }
    h.reset(), h.bind(1, k.name);
    while (h.step()) cells.at(h.column_int(0)).per_hour[k.name] = h.column_double(1);
  }
  const double exposure = 3 * 600.0;  // realizations × (duration − transient) [s]
  auto lt = con.prepare(
      "SELECT value, standard_error, lo, hi, skipped_probability FROM long_term_results WHERE response = ?1 AND "
      "quantity = ?2");
  const auto stored = [&](const std::string& response, const std::string& quantity, int column) {
    lt.reset(), lt.bind(1, response).bind(2, quantity);
    EXPECT_TRUE(lt.step()) << response << " " << quantity;
    return lt.column_double(column);
  };
  for (const auto& k : criteria) {
    double w = 0, mc_rate = 0, mc_cycles = 0, mean_of_rates = 0, sp_rate = 0, sp_cycles = 0;
    for (const auto& [id, cell] : cells) {
      const double closed = std::exp(-k.a * k.a / (2 * cell.m0) - k.v * k.v / (2 * cell.m2));
      w += cell.p;
      mc_rate += cell.p * cell.events.at(k.name) / exposure;
      mc_cycles += cell.p * cell.cycles.at(k.name) / exposure;
      mean_of_rates += cell.p * cell.per_hour.at(k.name);
      sp_rate += cell.p * cell.nu0 * closed;
      sp_cycles += cell.p * cell.nu0;
    }
    const double per_hour = stored(k.name, "events_per_hour", 0), se = stored(k.name, "events_per_hour", 1);
    const double lo = stored(k.name, "events_per_hour", 2), hi = stored(k.name, "events_per_hour", 3);
    const double per_cycle = stored(k.name, "probability_per_cycle", 0);
    const double per_cycle_se = stored(k.name, "probability_per_cycle", 1);
    const double spectral = stored(k.name, "spectral_events_per_hour", 0);
    const double spectral_cycle = stored(k.name, "spectral_probability_per_cycle", 0);
    std::cout << k.name << ": " << per_hour << " ± " << se << " per hour [" << lo << ", " << hi << "], spectral "
              << spectral << "; per cycle " << per_cycle << " ± " << per_cycle_se << ", spectral " << spectral_cycle
              << "\n";
    // The definition: pooled per-condition rates, weighted by probability; the per-condition means agree.
    EXPECT_NEAR(per_hour, 3600 * mc_rate / w, 1e-9 * per_hour);
    EXPECT_NEAR(per_hour, mean_of_rates / w, 1e-9 * per_hour);
    EXPECT_NEAR(per_cycle, mc_rate / mc_cycles, 1e-12);
    EXPECT_NEAR(spectral, 3600 * sp_rate / w, 1e-9 * spectral);
    EXPECT_NEAR(spectral_cycle, sp_rate / sp_cycles, 1e-12);
    EXPECT_NEAR(stored(k.name, "events_per_hour", 4), 0.0, 1e-12);  // every condition evaluated
    // Monte Carlo against the closed form within the bootstrap uncertainty (+ 5 %: the slope across a crossing
    // from a one-step difference, as in the per-condition test of test_campaign_modal.cpp).
    EXPECT_GT(se, 0.0);
    EXPECT_LE(lo, per_hour);
    EXPECT_GE(hi, per_hour);
    EXPECT_NEAR(per_hour, spectral, 3 * se + 0.05 * spectral);
    EXPECT_NEAR(per_cycle, spectral_cycle, 3 * per_cycle_se + 0.05 * spectral_cycle);
  }
  // The report prints the long-term table and the per-heading one.
  const auto report = run_cli("report " + db);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.out.find("Slamming and green water long term"), std::string::npos);
  EXPECT_NE(report.out.find("Slamming and green water per heading and speed"), std::string::npos);
}

}  // namespace
