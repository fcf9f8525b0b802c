// Rejected vessel files: exit code 2 and the exact message with file:line (docs/conventions.md).

#include <gtest/gtest.h>

#include "../support/run_cli.hpp"

namespace {

using seaway::test::run_cli;
using seaway::test::write_temp_file;

const std::string hull = "[hull]\ntype = \"wigley\"\nlength = 100.0\n";

TEST(VesselInput, NegativeDraft) {
  const auto path = write_temp_file("negative_draft.toml", hull + "[loading]\ndraft = -2.0\n[mass]\nkg = 5.0\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path + ":5: loading.draft = -2: out of range; allowed: 0 < draft m\n");
}

TEST(VesselInput, RollRadiusNotPositive) {
  const auto path = write_temp_file("kxx_zero.toml", hull + "[mass]\nkg = 5.0\nkxx = 0.0\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path + ":6: mass.kxx = 0: out of range; allowed: 0 < kxx m\n");
}

TEST(VesselInput, UnknownKey) {
  const auto path = write_temp_file("unknown_key.toml", hull + "lenght = 3.0\n[mass]\nkg = 5.0\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":4: hull.lenght = 3: unknown key; allowed: length, breadth, draft, depth, a1, a2, alpha, "
                            "cb, cm, cwp, lcb, stations, points, type, file, variant\n");
}

TEST(VesselInput, WigleyVariantWithAShapeKey) {
  const auto path = write_temp_file("variant_shape.toml", hull + "variant = \"III\"\nalpha = 1.0\n[mass]\nkg = 0.1\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":5: hull.alpha = 1: conflicts with hull.variant = \"III\"; allowed: omit it (the "
                            "variant fixes the shape; hull.length scales it)\n");
}

TEST(VesselInput, UnknownWigleyVariant) {
  const auto path = write_temp_file("variant_unknown.toml", hull + "variant = \"V\"\n[mass]\nkg = 5.0\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":4: hull.variant = \"V\": unknown Wigley variant; allowed: parabolic, I, II, III, IV\n");
}

TEST(VesselInput, BothKgAndGm) {
  const auto path = write_temp_file("kg_and_gm.toml", hull + "[mass]\nkg = 5.0\ngm = 1.0\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path + ":6: mass.gm = 1: both kg and gm given; allowed: one of kg, gm\n");
}

TEST(VesselInput, WeightTableTotalInconsistent) {
  const auto path = write_temp_file("weights_total.toml", hull +
                                                              "[mass]\nkg = 5.0\nmass = 3.0e6\nweights = [\n"
                                                              "  { x_from = -50.0, x_to = 0.0, mass = 1.0e6 },\n"
                                                              "  { x_from = 0.0, x_to = 50.0, mass = 1.0e6 },\n]\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":8: mass.weights = 2e+06 kg in total: differs from the ship mass 3e+06 kg by more "
                            "than 0.1 %; allowed: a table total within 0.1 % of mass.mass (default: the "
                            "displacement)\n");
}

TEST(VesselInput, WeightBlockOutsideTheHull) {
  const auto path = write_temp_file("weights_outside.toml", hull +
                                                                "[mass]\nkg = 5.0\nweights = [\n"
                                                                "  { x_from = -50.0, x_to = 0.0, mass = 1.0e6 },\n"
                                                                "  { x_from = 0.0, x_to = 60.0, mass = 1.0e6 },\n]\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":8: mass.weights.x_to = 60: outside the hull; allowed: -50 <= x <= 50 m (the "
                            "stations)\n");
}

// [roll_damping] model and the Ikeda inputs (docs/hull_and_hydrostatics.md, docs/strip_theory.md).
TEST(VesselInput, RollDampingUnknownModel) {
  const auto path = write_temp_file("roll_model.toml", hull + "[mass]\nkg = 5.0\n[roll_damping]\nmodel = \"ikda\"\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":7: roll_damping.model = \"ikda\": unknown model; allowed: \"fractions\", \"ikeda\"\n");
}

TEST(VesselInput, RollDampingIkedaKeyWithFractions) {
  const auto path =
      write_temp_file("roll_ikeda_key.toml", hull + "[mass]\nkg = 5.0\n[roll_damping]\nbilge_keel_breadth = 0.4\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":7: roll_damping.bilge_keel_breadth = 0.4: an Ikeda input with model = \"fractions\"; "
                            "allowed: model = \"ikeda\" in [roll_damping]\n");
}

TEST(VesselInput, RollDampingBilgeKeelWithoutLength) {
  const auto path =
      write_temp_file("roll_keel_length.toml",
                      hull + "[mass]\nkg = 5.0\n[roll_damping]\nmodel = \"ikeda\"\nbilge_keel_breadth = 0.4\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":8: roll_damping.bilge_keel_breadth = 0.4: bilge keels need both a breadth and a length; "
                            "allowed: roll_damping.bilge_keel_length > 0 m as well\n");
}

TEST(VesselInput, RollDampingBilgeKeelAngleOutOfRange) {
  const auto path = write_temp_file(
      "roll_keel_angle.toml", hull + "[mass]\nkg = 5.0\n[roll_damping]\nmodel = \"ikeda\"\nbilge_keel_angle = 95\n");
  const auto result = run_cli("hydrostatics " + path);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "seaway: error: " + path +
                            ":8: roll_damping.bilge_keel_angle = 95: out of range; allowed: 0 < bilge_keel_angle <= 90 "
                            "deg\n");
}

}  // namespace
