#include "rig/replay/kuemmerle_score.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rig::replay {
namespace {

Relation rel(double t1, double t2, double x, double y, double yaw) { return {t1, t2, x, y, yaw, 0}; }

TEST(Se2, ComposeAndInverseByHand) {
  // (1, 0, 90°) ⊕ (1, 0, 0) = (1, 1, 90°).
  const Se2 c = compose({1, 0, M_PI / 2}, {1, 0, 0});
  EXPECT_NEAR(c.x_m, 1.0, 1e-12);
  EXPECT_NEAR(c.y_m, 1.0, 1e-12);
  EXPECT_NEAR(c.yaw_rad, M_PI / 2, 1e-12);
  // (1, 1, 90°)^-1 = (-1, 1, -90°): the origin seen from (1, 1) facing +y.
  const Se2 i = inverse({1, 1, M_PI / 2});
  EXPECT_NEAR(i.x_m, -1.0, 1e-12);
  EXPECT_NEAR(i.y_m, 1.0, 1e-12);
  EXPECT_NEAR(i.yaw_rad, -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_pi(3 * M_PI / 2), -M_PI / 2, 1e-12);
}

TEST(KuemmerleScore, AnExactEstimateHasZeroError) {
  // The robot drives 1 m along +y having turned to face +y: relations from the true poses.
  const std::vector<TimedPose> poses = {{10.0, {2, 3, M_PI / 2}}, {11.0, {2, 4, M_PI / 2}}, {12.0, {2, 4, M_PI}}};
  const std::vector<Relation> rels = {rel(10.0, 11.0, 1.0, 0.0, 0.0), rel(11.0, 12.0, 0.0, 0.0, M_PI / 2),
                                      rel(10.0, 12.0, 1.0, 0.0, M_PI / 2)};
  const Score s = score_relations(poses, rels);
  EXPECT_EQ(s.covered, 3u);
  EXPECT_DOUBLE_EQ(s.relations_covered, 1.0);
  EXPECT_NEAR(*s.trans_error_mean_m, 0.0, 1e-12);
  EXPECT_NEAR(*s.trans_error_std_m, 0.0, 1e-6);
  EXPECT_NEAR(*s.rot_error_mean_deg, 0.0, 1e-9);
}

TEST(KuemmerleScore, KnownOffsetsGiveTheirErrors) {
  // Estimate at t1 (0, 0, 90°), at t2 (0, 2, 90°): δ_est = (2, 0, 0) in the t1 frame.
  // Truth (1.5, 0, 0): error 0.5 m, 0°. Truth (2, 0, 10°): δ_est ⊖ δ_true = (0, 0, -10°) →
  // 0 m, 10°. Truth (2, 0.3, 0): 0.3 m.
  const std::vector<TimedPose> poses = {{1.0, {0, 0, M_PI / 2}}, {2.0, {0, 2, M_PI / 2}}};
  const double ten = 10.0 * M_PI / 180.0;
  const std::vector<Relation> rels = {rel(1.0, 2.0, 1.5, 0.0, 0.0), rel(1.0, 2.0, 2.0, 0.0, ten),
                                      rel(1.0, 2.0, 2.0, 0.3, 0.0)};
  const Score s = score_relations(poses, rels);
  ASSERT_EQ(s.errors.size(), 3u);
  EXPECT_NEAR(s.errors[0].trans_m, 0.5, 1e-12);
  EXPECT_NEAR(s.errors[0].rot_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.errors[1].trans_m, 0.0, 1e-12);
  EXPECT_NEAR(s.errors[1].rot_rad, ten, 1e-12);
  EXPECT_NEAR(s.errors[2].trans_m, 0.3, 1e-12);
  EXPECT_NEAR(*s.trans_error_mean_m, 0.8 / 3.0, 1e-12);
  // Population std of {0.5, 0, 0.3}: mean 0.26667, variance (0.05444+0.07111+0.00111)/3.
  EXPECT_NEAR(*s.trans_error_std_m, std::sqrt((0.5 * 0.5 + 0.3 * 0.3) / 3.0 - std::pow(0.8 / 3.0, 2)), 1e-12);
  EXPECT_NEAR(*s.rot_error_mean_deg, 10.0 / 3.0, 1e-9);
  // Median of {0.5, 0, 0.3}: the middle one.
  EXPECT_NEAR(*s.trans_error_median_m, 0.3, 1e-12);
  // With a fourth relation of 0.1 m ({0, 0.1, 0.3, 0.5}): the mean of the two middle ones.
  std::vector<Relation> four = rels;
  four.push_back(rel(1.0, 2.0, 2.1, 0.0, 0.0));
  EXPECT_NEAR(*score_relations(poses, four).trans_error_median_m, 0.2, 1e-12);
}

TEST(KuemmerleScore, RotationalErrorWrapsAroundPi) {
  // Estimated turn +179°, true turn -179°: 2° apart, not 358°.
  const double d = M_PI / 180.0;
  const RelationError e = relation_error({0, 0, 0}, {0, 0, 179 * d}, rel(0, 1, 0, 0, -179 * d));
  EXPECT_NEAR(e.rot_rad, 2 * d, 1e-9);
}

TEST(KuemmerleScore, TimesMatchWithinTheToleranceOrTheRelationIsNotCovered) {
  const std::vector<TimedPose> poses = {{1.0, {0, 0, 0}}, {2.00005, {1, 0, 0}}, {3.0, {2, 0, 0}}};
  const std::vector<Relation> rels = {rel(1.0, 2.0, 1.0, 0.0, 0.0),    // 50 µs off: matched
                                      rel(1.0, 2.5, 1.0, 0.0, 0.0),    // no scan at 2.5
                                      rel(0.5, 3.0, 2.0, 0.0, 0.0),    // no scan at 0.5
                                      rel(2.0002, 3.0, 1.0, 0.0, 0.0)}; // 150 µs off
  const Score s = score_relations(poses, rels);
  EXPECT_EQ(s.relations, 4u);
  EXPECT_EQ(s.covered, 1u);
  EXPECT_DOUBLE_EQ(s.relations_covered, 0.25);
  EXPECT_NEAR(*s.trans_error_mean_m, 0.0, 1e-12);
  const Score none = score_relations(poses, {rel(5, 6, 0, 0, 0)});
  EXPECT_EQ(none.covered, 0u);
  EXPECT_FALSE(none.trans_error_mean_m.has_value());
}

TEST(KuemmerleScore, SpansAreScoredInTheirBins) {
  // The estimate stands still at x = 0 from t = 0 to 100 s; the truth says it moved: spans of
  // 1 s (0.1 m and 0.3 m off), 2 s (on the first bin's edge, 0.2 m), 10 s (1 m) and 60 s (4 m).
  std::vector<TimedPose> poses;
  for (int t = 0; t <= 100; ++t) poses.push_back({static_cast<double>(t), {0, 0, 0}});
  const std::vector<Relation> rels = {rel(0, 1, 0.1, 0, 0), rel(5, 6, 0.3, 0, 0), rel(10, 12, 0.2, 0, 0),
                                      rel(20, 30, 1.0, 0, 0), rel(30, 90, 0.0, 4.0, 0)};
  const Score s = score_relations(poses, rels);  // edges 2 s and 20 s
  ASSERT_EQ(s.by_span.size(), 3u);
  const SpanScore& short_ = s.by_span[0];
  EXPECT_DOUBLE_EQ(short_.min_span_s, 0.0);
  EXPECT_DOUBLE_EQ(short_.max_span_s, 2.0);
  EXPECT_EQ(short_.covered, 3u);
  EXPECT_NEAR(*short_.trans_error_mean_m, 0.2, 1e-12);
  EXPECT_NEAR(*short_.trans_error_median_m, 0.2, 1e-12);
  EXPECT_NEAR(short_.share_of_trans_error, 0.6 / 5.6, 1e-12);
  EXPECT_EQ(s.by_span[1].covered, 1u);
  EXPECT_NEAR(*s.by_span[1].trans_error_mean_m, 1.0, 1e-12);
  EXPECT_EQ(s.by_span[2].covered, 1u);
  EXPECT_TRUE(std::isinf(s.by_span[2].max_span_s));
  EXPECT_NEAR(*s.by_span[2].trans_error_mean_m, 4.0, 1e-12);
  EXPECT_NEAR(s.by_span[2].share_of_trans_error, 4.0 / 5.6, 1e-12);
  EXPECT_NEAR(s.errors[4].span_s, 60.0, 1e-12);
  // Other edges; a bin with no relation has no errors and no share.
  ScoreOptions o;
  o.span_edges_s = {0.5, 100.0, 1000.0};
  const Score t = score_relations(poses, rels, o);
  ASSERT_EQ(t.by_span.size(), 4u);
  EXPECT_EQ(t.by_span[0].covered, 0u);
  EXPECT_FALSE(t.by_span[0].trans_error_mean_m.has_value());
  EXPECT_DOUBLE_EQ(t.by_span[0].share_of_trans_error, 0.0);
  EXPECT_EQ(t.by_span[1].covered, 5u);
  EXPECT_EQ(t.by_span[3].covered, 0u);
}

}  // namespace
}  // namespace rig::replay
