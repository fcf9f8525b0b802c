// Campaigns of a vessel file (issue 7): the strip modal-potential model of examples/merchant_lewis.toml runs
// every realization of a small campaign and stores its outputs (sectional loads and point outputs included); and
// the long-term cross-check of issue 7 with the modal model: the linear Monte Carlo long-term midship VBM at 1e-8
// per peak against the long-term integration of Rayleigh short-term distributions from the model's own
// frequency-domain transfer functions.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seaway/engine/modal/modal_model.hpp"
#include "seaway/engine/vessel/vessel_file.hpp"
#include "seaway/spectra/spectral_moments.hpp"
#include "seaway/spectra/spectrum_factory.hpp"
#include "test_campaign_fixture.hpp"

namespace {

using seaway::test::run_cli;
using seaway::test::sql_int;
using seaway::test::temp_db;

/// A campaign on the merchant ship of examples/merchant_lewis.toml (L = 120 m), `seas` and `extra` TOML text.
std::string merchant_campaign(const std::string& seas, const std::string& headings, double duration, int realizations,
                              const std::string& outputs, const std::string& extra) {
  return "name = \"merchant-test\"\n[vessel]\nfile = \"" + std::string(SEAWAY_SOURCE_DIR) +
         "/examples/merchant_lewis.toml\"\n[seas]\n" + seas + "[headings]\nvalues = " + headings +
         "\n[simulation]\nduration = " + std::to_string(duration) +
         "\ndt = 0.05\nramp = 20\ntransient = 30\nrealizations = " + std::to_string(realizations) +
         "\nseed = 11\nlinear = true\n[responses]\noutputs = " + outputs + "\n" + extra;
}

TEST(CampaignModal, VesselFileCampaignRunsEveryRealizationAndStoresItsOutputs) {
  const auto text = merchant_campaign(
      "[[seas.states]]\nhs = 2.0\ntz = 7.0\nprobability = 0.6\n[[seas.states]]\nhs = 4.0\ntz = 8.5\nprobability = "
      "0.4\n",
      "[135, 180]", 200, 2, "[\"heave\", \"pitch\", \"vbm_x0\", \"relmot@55:0\"]",
      "[long_term]\nbootstrap = 10\n[[responses.fatigue]]\noutput = \"vbm_x0\"\nstress_factor = 3.3e-7\n");
  const auto file = seaway::test::write_temp_file("merchant_small.toml", text);
  const auto check = run_cli("check " + file);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.out.find("conditions: 4\n"), std::string::npos) << check.out;
  const auto db = temp_db("merchant_small");
  const auto run = run_cli("run " + file + " --db " + db + " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(sql_int(db, "SELECT count(*) FROM realizations WHERE status = 'done'"), 8);
  EXPECT_EQ(sql_int(db, "SELECT count(*) FROM realizations WHERE status != 'done'"), 0);
  // One statistics row per done realization and output, each with a positive standard deviation.
  EXPECT_EQ(sql_int(db, "SELECT count(*) FROM realization_statistics"), 8 * 4);
  for (const std::string output : {"heave", "pitch", "vbm_x0", "relmot@55:0"}) {
    EXPECT_EQ(sql_int(db, "SELECT count(*) FROM realization_statistics WHERE response = '" + output + "' AND std > 0"),
              8)
        << output;
    // Each condition has its Monte Carlo result and its spectral reference from the twin.
    EXPECT_EQ(
        sql_int(db, "SELECT count(DISTINCT condition_id) FROM spectral_references WHERE response = '" + output + "'"),
        4)
        << output;
  }
  // The fatigue damage of the midship cut is positive in every realization.
  EXPECT_EQ(sql_int(db, "SELECT count(*) FROM realization_statistics WHERE response = 'vbm_x0' AND damage > 0"), 8);
}

double long_term_value(const std::string& db, const std::string& response, const std::string& quantity,
                       const std::string& column) {
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto q = con.prepare("SELECT " + column + " FROM long_term_results WHERE response = '" + response +
                       "' AND quantity = '" + quantity + "' AND argument = 1e-8");
  EXPECT_TRUE(q.step()) << quantity;
  return q.column_double(0);
}

TEST(CampaignModal, LongTermMidshipVbmAtOneInHundredMillionMatchesSpectralRayleighIntegration) {
  const auto text = merchant_campaign("scatter = \"" + std::string(SEAWAY_DATA_DIR) +
                                          "/reference/iacs_rec34_north_atlantic.csv\"\nprobability_cover = 0.3\n",
                                      "[180]", 630, 4, "[\"vbm_x0\"]",
                                      "[long_term]\nbootstrap = 100\npeak_model = \"rayleigh\"\n"
                                      "probability_levels = [1e-8]\n");
  const auto db = temp_db("merchant_long_term");
  const auto run = run_cli("run " + seaway::test::write_temp_file("merchant_lt.toml", text) + " --db " + db +
                           " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(sql_int(db, "SELECT count(*) FROM realizations WHERE status = 'done'"), 20);

  // The reference, independent of the campaign's spectral code: the continuous JONSWAP (γ = 3.3) of each cell,
  // |H|² of the midship VBM from the modal model's own frequency-domain twin (Simulator::transfer_functions,
  // head seas, zero speed so ω_e = ω) tabulated on 0.05 … 3 rad/s (a 120 m ship: |H| of the VBM is negligible
  // beyond) and interpolated linearly, m0 and m2 by quadrature, Rayleigh peaks at the zero up-crossing rate
  // ν0 = √(m2/m0)/2π (Rice 1944, narrow-band limit), Q_LT(x) = Σ p ν0 exp(−x²/2m0) / Σ p ν0 = 1e-8 by bisection.
  const auto vessel = seaway::engine::build_vessel(
      seaway::engine::read_vessel_file(std::string(SEAWAY_SOURCE_DIR) + "/examples/merchant_lewis.toml"));
  const auto simulator = seaway::engine::make_modal_simulator(vessel, 0.0);
  const std::vector<std::string> output{"vbm_x0"};
  constexpr int n = 300;
  constexpr double w_lo = 0.05, w_hi = 3.0, dw = (w_hi - w_lo) / (n - 1);
  std::vector<double> h2(n);
  for (int i = 0; i < n; ++i)
    h2[i] = std::norm(simulator->transfer_functions(output, w_lo + i * dw, std::numbers::pi)[0]);
  const auto h2_at = [&](double w) {
    const double u = std::clamp((w - w_lo) / dw, 0.0, n - 1.0);
    const auto i = std::min(static_cast<int>(u), n - 2);
    return h2[i] + (u - i) * (h2[i + 1] - h2[i]);
  };
  struct Cell {
    double p, nu, m0;
  };
  std::vector<Cell> cells;
  {
    seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
    auto q = con.prepare("SELECT hs, tz, probability FROM conditions ORDER BY condition_id");
    while (q.step()) {
      seaway::spectra::SpectrumSpec spec;
      spec.type = "jonswap";
      spec.values = {{"hs", q.column_double(0)}, {"tz", q.column_double(1)}, {"gamma", 3.3}};
      const auto spectrum = seaway::spectra::make_spectrum(spec);
      const double m0 = seaway::spectra::weighted_integral(*spectrum, h2_at, w_lo, w_hi);
      const double m2 = seaway::spectra::weighted_integral(
          *spectrum, [&](double w) { return h2_at(w) * w * w; }, w_lo, w_hi);
      cells.push_back({q.column_double(2), std::sqrt(m2 / m0) / (2 * std::numbers::pi), m0});
    }
  }
  ASSERT_EQ(cells.size(), 5u);
  const auto q_lt = [&](double x) {
    double num = 0, den = 0;
    for (const auto& c : cells) num += c.p * c.nu * std::exp(-x * x / (2 * c.m0)), den += c.p * c.nu;
    return num / den;
  };
  double lo = 0, hi = 1e12;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (q_lt(mid) > 1e-8 ? lo : hi) = mid;
  }
  const double reference = 0.5 * (lo + hi);
  const double mc = long_term_value(db, "vbm_x0", "level_at_probability", "value");
  const double se = long_term_value(db, "vbm_x0", "level_at_probability", "standard_error");
  const double spectral = long_term_value(db, "vbm_x0", "spectral_level_at_probability", "value");
  std::cout << "long-term midship VBM at 1e-8: Monte Carlo " << mc << " ± " << se << " N·m, reference " << reference
            << " N·m, campaign's spectral " << spectral << " N·m\n";
  EXPECT_GT(se, 0.0);
  EXPECT_NEAR(mc, reference, 3 * se);
  // The campaign's own spectral reference (discretised sea, |H|² on the realizations' grid): within 2 %.
  EXPECT_NEAR(spectral / reference, 1.0, 0.02);
}

// Slamming (Ochi 1964) and green water from the Monte Carlo series of the bow relative motion against the
// closed form of a stationary Gaussian process: by Rice (1944) the rate of up-crossings of a level a with a
// slope above v, over the zero up-crossing rate, is exp(−a²/2σ_r²)·exp(−v²/2σ_v²) (r and ṙ independent), with
// σ_r² = m0 and σ_v² = m2 of the relative motion (its spectral_references row: the twin's |H|² over the sea).
TEST(CampaignModal, SlammingAndGreenWaterProbabilitiesMatchTheGaussianClosedForm) {
  const std::string criteria =
      "[[operability.criteria]]\noutput = \"relmot@55:0\"\nstatistic = \"slamming\"\nthreshold = 2.0\n"
      "velocity_threshold = 1.0\nlimit = 0.9\n"
      "[[operability.criteria]]\noutput = \"relmot@55:0\"\nstatistic = \"slamming\"\nthreshold = 3.0\n"
      "velocity_threshold = 2.0\nlimit = 0.9\n"
      "[[operability.criteria]]\noutput = \"relmot@55:0\"\nstatistic = \"green_water\"\nthreshold = 3.0\n"
      "limit = 0.9\n";
  const auto text = merchant_campaign("[[seas.states]]\nhs = 6.0\ntz = 9.0\n", "[180]", 1230, 6, "[\"relmot@55:0\"]",
                                      "[long_term]\nbootstrap = 10\n" + criteria);
  const auto db = temp_db("merchant_slamming");
  const auto run = run_cli("run " + seaway::test::write_temp_file("merchant_slam.toml", text) + " --db " + db +
                           " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto ref = con.prepare("SELECT m0, m2 FROM spectral_references WHERE response = 'relmot@55:0'");
  ASSERT_TRUE(ref.step());
  const double m0 = ref.column_double(0), m2 = ref.column_double(1);
  const struct {
    std::string name;
    double a, v;
  } cases[] = {{"criterion0:slamming:relmot@55:0", 2.0, 1.0},
               {"criterion1:slamming:relmot@55:0", 3.0, 2.0},
               {"criterion2:green_water:relmot@55:0", 3.0, 0.0}};
  for (const auto& c : cases) {
    const double closed = std::exp(-c.a * c.a / (2 * m0) - c.v * c.v / (2 * m2));
    const auto value = [&](const std::string& quantity, int column) {
      auto q = con.prepare("SELECT value, standard_error FROM condition_results WHERE response = '" + c.name +
                           "' AND quantity = '" + quantity + "'");
      EXPECT_TRUE(q.step()) << c.name << " " << quantity;
      return q.column_double(column);
    };
    const double mc = value("probability", 0), se = value("probability", 1);
    const double spectral = value("spectral_probability", 0);
    std::cout << c.name << ": Monte Carlo " << mc << " ± " << se << ", closed form " << closed << "\n";
    EXPECT_NEAR(spectral, closed, 1e-12 * closed);
    EXPECT_GT(mc, 0.0);
    EXPECT_NEAR(mc, closed, 3 * se + 0.01);  // 0.01: the slope across a crossing by a one-step difference
  }
  // The events are counted in every realization (upcrossings column of the event rows).
  EXPECT_EQ(sql_int(db,
                    "SELECT count(*) FROM realization_statistics WHERE response LIKE 'criterion%' AND "
                    "upcrossings > 0"),
            18);
}

// Issue 14, defect 9: the hull is symmetric port–starboard, so in a long-crested head sea (180°) nothing
// excites roll at any order and the nonlinear model's roll stays at round-off (symmetry, not a tolerance of the
// model): it never completes a zero up-crossing period, so it has no peaks. That is a result (a done
// realization, zero up-crossings, an empty peak list stored as a zero-length blob), not a storage error; heave
// next to it has its peaks.
TEST(CampaignModal, NonlinearHeadSeaRollWithoutZeroCrossingsIsAResultWithNoPeaks) {
  auto text = merchant_campaign("[[seas.states]]\nhs = 2.0\ntp = 8.0\n", "[180]", 200, 1, "[\"heave\", \"roll\"]", "");
  text.replace(text.find("linear = true"), 13, "linear = false");
  const auto file = seaway::test::write_temp_file("merchant_head_roll.toml", text);
  const auto db = temp_db("merchant_head_roll");
  const auto run = run_cli("run " + file + " --db " + db + " --threads 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(sql_int(db, "SELECT count(*) FROM realizations WHERE status = 'done'"), 1);
  seaway::db::Connection con(db, seaway::db::OpenMode::read_only);
  auto roll =
      con.prepare("SELECT max(abs(max), abs(min)), upcrossings FROM realization_statistics WHERE response = 'roll'");
  ASSERT_TRUE(roll.step());
  EXPECT_LT(roll.column_double(0), 1e-9);  // [rad]: round-off, against heave amplitudes of order 1 m
  EXPECT_LE(roll.column_int(1), 1);        // at most one crossing of round-off noise: no complete period
  EXPECT_EQ(sql_int(db, "SELECT length(peaks) FROM realization_peaks WHERE response = 'roll' AND peaks IS NOT NULL"),
            0);
  // Heave in Tp = 8 s over 170 s of record: about 20 peaks (Tz ≈ 0.78 Tp for JONSWAP γ = 3.3).
  EXPECT_GT(sql_int(db, "SELECT length(peaks) / 8 FROM realization_peaks WHERE response = 'heave'"), 10);
  // The report of the campaign prints (the results step takes a response without peaks).
  const auto report = run_cli("report " + db + " --format csv");
  EXPECT_EQ(report.exit_code, 0) << report.output;
}

}  // namespace
