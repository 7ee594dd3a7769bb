// Loop closing and back-correction (target/slam keyframes.h, loop_closure.h): the keyframe
// chain when full, the spread of a correction over a drifted stretch and the map lines that
// move with it, and the wide search's refusals (a corridor of identical door frames must
// not close; a loop needs support on both sides and persistence; a corridor's opposite wall
// is an alias, not a rival).
#include <gtest/gtest.h>

#include <cmath>

#include "target/slam/keyframes.h"
#include "target/slam/line_map.h"
#include "target/slam/loop_closure.h"
#include "target/slam/ortho_slam.h"
#include "target/slam/param_check.h"

namespace icam::slam {
namespace {

MapLine line(Axis axis, float offset_m, float from_m, float to_m, uint16_t keyframe, uint16_t points = 100) {
  MapLine m;
  m.axis = axis;
  m.offset_m = offset_m;
  m.from_m = from_m;
  m.to_m = to_m;
  m.points = points;
  m.keyframe = keyframe;
  return m;
}

OrthoLine scan_line(Axis axis, float offset_m, float from_m, float to_m) {
  OrthoLine l;
  l.axis = axis;
  l.offset_m = offset_m;
  l.from_m = from_m;
  l.to_m = to_m;
  l.points = 50;
  return l;
}

TEST(SlamKeyframes, AFullChainDropsEveryOtherKeyframeAndStillCoversTheFlight) {
  KeyframeChain chain;
  const uint32_t n = 3u * kMaxKeyframes;
  for (uint32_t k = 0; k < n; ++k) chain.push(static_cast<float>(k), 0.0f, 0.01f * static_cast<float>(k), 0.0f);
  EXPECT_LE(chain.size(), kMaxKeyframes);
  EXPECT_GE(chain.thinned(), 2u);
  EXPECT_EQ(chain[0].seq, 0u);          // the start is kept
  EXPECT_EQ(chain.newest_seq(), n - 1);  // and the newest
  for (uint16_t i = 1; i < chain.size(); ++i) EXPECT_GT(chain[i].seq, chain[i - 1].seq);
  // Evenly spaced (the newest apart): every 2^thinned map updates, from the start on.
  const uint32_t stride = 1u << chain.thinned();
  for (uint16_t i = 0; i + 1 < chain.size(); ++i) EXPECT_EQ(chain[i].seq, i * stride) << i;
  // A dropped keyframe's variance is interpolated between the kept ones around it (the
  // variance here is linear in seq, so exactly).
  for (uint32_t seq : {1u, 7u, n / 2, n - 2}) {
    EXPECT_NEAR(chain.variance_at(seq, true), 0.01f * static_cast<float>(seq), 1e-3f) << seq;
  }
  // A map line's 16-bit anchor unwraps to its full seq.
  EXPECT_EQ(chain.unwrap(static_cast<uint16_t>(n - 5)), n - 5);
}

TEST(SlamKeyframes, CorrectionGoesToTheDeadReckonedStretchAndTheLinesMoveWithIt) {
  // 10 keyframes measured (little variance), then 10 dead-reckoned (much), along x: the
  // estimate drifted +1 m over the dead-reckoned stretch; the loop closes with -1 m.
  SlamParams p;
  KeyframeChain chain;
  float var = 0.0f;
  for (uint32_t k = 0; k < 20; ++k) {
    const float g = k < 10 ? p.keyframe_measured_growth_mps : p.unmeasured_growth_mps;
    if (k > 0) var += g * g;  // one second a keyframe
    chain.push(static_cast<float>(k), 0.0f, var, 0.0f);
  }
  LineMap map;
  map.begin_update();
  // A wall across x seen at keyframe 5 (measured stretch), one seen at keyframe 19 (the end
  // of the drift: mapped 1 m too far east), and the true one mapped at keyframe 2: after
  // the correction the drifted one coincides with it and merges.
  ASSERT_EQ(map.integrate(line(Axis::kY, 4.0f, 0.0f, 2.0f, 5), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(line(Axis::kY, 21.0f, -1.0f, 1.0f, 19, 50), p), Integration::kAdded);
  ASSERT_EQ(map.integrate(line(Axis::kY, 20.0f, -1.0f, 1.5f, 2), p), Integration::kAdded);
  // A wall along x mapped at keyframe 15: its extent moves with the x correction there.
  ASSERT_EQ(map.integrate(line(Axis::kX, 3.0f, 14.0f, 16.0f, 15), p), Integration::kAdded);
  (void)map.optimise(p);

  AxisCorrection c;
  c.world_x = true;
  c.correction_m = -1.0f;
  c.from_seq = 2;
  c.from_var_m2 = chain.variance_at(2, true);
  c.now_var_m2 = var;
  map.begin_update();
  const uint16_t moved = back_correct(c, chain, map);
  const uint16_t merges = map.optimise(p);
  EXPECT_GE(moved, 3);
  EXPECT_EQ(merges, 1);  // the drifted wall met the old one
  // Keyframes: the pinned end and before unchanged, the measured stretch almost, the end all.
  EXPECT_FLOAT_EQ(chain[2].x_m, 2.0f);
  EXPECT_NEAR(chain[9].x_m, 9.0f, 0.02f);
  EXPECT_NEAR(chain[19].x_m, 18.0f, 1e-4f);
  // Keyframe 15 is 6 of the 10 dead-reckoned seconds in: 0.6 of the correction (the
  // measured seconds add 1 % of a dead-reckoned one's variance each).
  const float share15 = (chain.variance_at(15, true) - c.from_var_m2) / (var - c.from_var_m2);
  EXPECT_NEAR(share15, 0.6f, 0.02f);
  EXPECT_NEAR(chain[15].x_m, 15.0f - share15, 1e-4f);
  bool saw_wall = false, saw_along = false, saw_measured = false;
  for (const MapLine& m : map) {
    if (m.axis == Axis::kY && std::fabs(m.offset_m - 20.0f) < 0.05f) {
      saw_wall = true;
      EXPECT_LE(m.from_m, -1.0f);  // the two extents united
    }
    if (m.axis == Axis::kY && std::fabs(m.offset_m - 4.0f) < 0.05f) saw_measured = true;
    if (m.axis == Axis::kX) {
      saw_along = true;
      EXPECT_FLOAT_EQ(m.offset_m, 3.0f);  // a wall along x keeps its y
      EXPECT_NEAR(m.from_m, 14.0f - share15, 1e-4f);
    }
  }
  EXPECT_TRUE(saw_wall);
  EXPECT_TRUE(saw_measured);
  EXPECT_TRUE(saw_along);
  EXPECT_EQ(map.size(), 3);
}

TEST(SlamKeyframes, ALaterLoopIsSpreadOnlyAfterWhereTheAxisWasLastPutOnTheOldMap) {
  // x over 25 keyframes (a second each): measured 0-5, dead-reckoned 5-10 (drifted +1 m),
  // a loop at 10 onto old lines of keyframe 0 puts it right; measured against those old
  // lines 10-15 (each update ties x there); dead-reckoned 15-24 (+0.5 m); a second loop at
  // 24 rests on old lines of keyframe 3. Pinned at the last tie (15) it leaves the first
  // loop's stretch as that loop put it; pinned at 3 it bends it back by a third of its metre.
  SlamParams p;
  auto build = [&](KeyframeChain& chain, float& var) {
    var = 0.0f;
    for (uint32_t k = 0; k < 25; ++k) {
      const bool measured = k <= 5 || (k > 10 && k <= 15);
      const float g = measured ? p.keyframe_measured_growth_mps : p.unmeasured_growth_mps;
      if (k > 0) var += g * g;
      chain.push(static_cast<float>(k), 0.0f, var, 0.0f);
    }
  };
  auto correction = [](const KeyframeChain& chain, float var, float c_m, uint32_t from) {
    AxisCorrection c;
    c.world_x = true;
    c.correction_m = c_m;
    c.from_seq = from;
    c.from_var_m2 = chain.variance_at(from, true);
    c.now_var_m2 = var;
    return c;
  };
  for (const bool pinned : {true, false}) {
    KeyframeChain chain;
    float var = 0.0f;
    build(chain, var);
    LineMap map;
    // The first loop as closed at keyframe 10 (the chain up to there; keyframe 10 gets all).
    AxisCorrection first = correction(chain, chain.variance_at(10, true), -1.0f, 0);
    ChainPins pins;
    first.from_seq = pins.spread_from(true, 0);
    (void)back_correct(first, chain, map);
    for (uint32_t k = 10; k <= 15; ++k) pins.tie(true, k);
    const float at10 = chain[10].x_m;
    const float at5 = chain[5].x_m;
    EXPECT_NEAR(at10, 9.0f, 1e-4f);
    // The second loop; its own old lines are keyframe 3's.
    LoopMatch second;
    second.found = true;
    second.correction_m = -0.5f;
    second.anchor_seq = 3;
    const AxisCorrection c = loop_correction(second, true, var, chain, pinned ? pins : ChainPins{});
    const uint32_t from = c.from_seq;
    EXPECT_FLOAT_EQ(c.from_var_m2, chain.variance_at(from, true));  // the shares count from the pin
    (void)back_correct(c, chain, map);
    EXPECT_NEAR(chain[24].x_m, 24.0f - 1.0f - 0.5f, 1e-4f);  // the current pose: pinned to the old lines
    if (pinned) {
      EXPECT_EQ(from, 15u);
      EXPECT_FLOAT_EQ(chain[10].x_m, at10);
      EXPECT_FLOAT_EQ(chain[5].x_m, at5);
      EXPECT_FLOAT_EQ(chain[15].x_m, 14.0f);
      EXPECT_NEAR(chain[20].x_m, 19.0f - 0.5f * 5.0f / 9.0f, 1e-3f);  // 5 of the 9 drifting seconds
    } else {
      // The 5 drifting seconds before keyframe 10 against the 9 after 15: 5/14 of 0.5 m.
      EXPECT_NEAR(chain[10].x_m - at10, -0.5f * 5.0f / 14.0f, 0.01f);
    }
  }
}

// A chain of `n` keyframes so that map lines anchored at 0 are old.
KeyframeChain old_chain(uint32_t n) {
  KeyframeChain chain;
  for (uint32_t k = 0; k < n; ++k) chain.push(0.0f, 0.0f, 0.0f, 0.0f);
  return chain;
}

TEST(SlamLoopSearch, AWallPatternBeyondTheNormalSearchIsFoundOnlyWithSupportOnBothSidesAndPersistence) {
  SlamParams p;
  const KeyframeChain chain = old_chain(p.loop_min_age_keyframes + 5);
  LineMap map;
  map.begin_update();
  // Old walls across x at x = 0 and x = 6 (both sides of a vehicle at x = 3).
  (void)map.integrate(line(Axis::kY, 0.0f, -2.0f, 2.0f, 0), p);
  (void)map.integrate(line(Axis::kY, 6.0f, -2.0f, 2.0f, 0), p);
  (void)map.optimise(p);
  // The vehicle is really at x = 3 but believes it is at 5.5 (2.5 m off, beyond max_search_m).
  OrthoLines scan;
  (void)scan.push_back(scan_line(Axis::kY, -3.0f, -1.5f, 1.5f));
  (void)scan.push_back(scan_line(Axis::kY, 3.0f, -1.5f, 1.5f));
  LoopQuery q;
  q.line_axis = Axis::kY;
  q.across_m = 5.5f;
  q.along_m = 0.0f;
  Candidates scratch;
  const LoopMatch m = search_loop(q, scan, map, chain, p, scratch);
  ASSERT_TRUE(m.found);
  EXPECT_GT(2.5f, p.max_search_m);
  EXPECT_NEAR(m.correction_m, -2.5f, 1e-4f);
  EXPECT_TRUE(m.both_sides);
  EXPECT_EQ(m.lines, 2);
  // Persistence: applied only at the loop_persist_updates-th agreeing update.
  LoopTracker tracker;
  for (uint8_t k = 1; k < p.loop_persist_updates; ++k) EXPECT_FALSE(tracker.confirm(m, p));
  EXPECT_TRUE(tracker.confirm(m, p));
  // A disagreeing update in between starts over.
  LoopMatch other = m;
  other.correction_m += 1.0f;
  for (uint8_t k = 1; k < p.loop_persist_updates; ++k) EXPECT_FALSE(tracker.confirm(m, p));
  EXPECT_FALSE(tracker.confirm(other, p));
  EXPECT_FALSE(tracker.confirm(m, p));

  // One side only: refused.
  OrthoLines one_side;
  (void)one_side.push_back(scan_line(Axis::kY, 3.0f, -1.5f, 1.5f));
  (void)one_side.push_back(scan_line(Axis::kY, 3.02f, 1.6f, 2.0f));
  EXPECT_FALSE(search_loop(q, one_side, map, chain, p, scratch).found);
  // The same walls mapped recently (young lines): not a loop.
  const KeyframeChain young = old_chain(5);
  EXPECT_FALSE(search_loop(q, scan, map, young, p, scratch).found);
}

TEST(SlamLoopSearch, ACorridorOfIdenticalDoorFramesDoesNotCloseFalsely) {
  // Door frames across x every 2 m along a corridor (old map lines), the scan sees three of
  // them on either side: every 2 m shift fits as well as the true one.
  SlamParams p;
  const KeyframeChain chain = old_chain(p.loop_min_age_keyframes + 5);
  LineMap map;
  map.begin_update();
  for (int k = -6; k <= 6; ++k) {
    (void)map.integrate(line(Axis::kY, 2.0f * static_cast<float>(k), 1.5f, 2.0f, 0), p);
    (void)map.integrate(line(Axis::kY, 2.0f * static_cast<float>(k) + 0.2f, -2.0f, -1.5f, 0), p);
  }
  (void)map.optimise(p);
  OrthoLines scan;
  for (int k = -1; k <= 1; ++k) {
    if (k == 0) continue;
    (void)scan.push_back(scan_line(Axis::kY, 2.0f * static_cast<float>(k) + 0.7f, 1.5f, 2.0f));
    (void)scan.push_back(scan_line(Axis::kY, 2.0f * static_cast<float>(k) + 0.9f, -2.0f, -1.5f));
  }
  LoopQuery q;
  q.line_axis = Axis::kY;
  q.across_m = 1.3f;  // the true position is any of ..., -0.7, 1.3, 3.3, ...
  Candidates scratch;
  const LoopMatch m = search_loop(q, scan, map, chain, p, scratch);
  EXPECT_FALSE(m.found);
  EXPECT_GT(m.rival_ratio, p.loop_max_rival_ratio);
}

// A corridor 2 m wide mapped long ago (old walls across x at x = 0 and x = 2); the vehicle
// is really at x = 1 and believes it is at 1.8. Each scan wall also fits the opposite old
// wall, one corridor width off, with one line: ACES's every revisit (rival 0.50-0.52).
struct Corridor {
  SlamParams p;
  KeyframeChain chain = old_chain(p.loop_min_age_keyframes + 5);
  LineMap map;
  OrthoLines scan;
  LoopQuery q;
  Candidates scratch;
  Corridor() {
    map.begin_update();
    (void)map.integrate(line(Axis::kY, 0.0f, -3.0f, 3.0f, 0), p);
    (void)map.integrate(line(Axis::kY, 2.0f, -3.0f, 3.0f, 0), p);
    (void)map.optimise(p);
    (void)scan.push_back(scan_line(Axis::kY, -1.0f, -2.0f, 2.0f));  // west wall, 4 m seen
    (void)scan.push_back(scan_line(Axis::kY, 1.0f, -1.5f, 1.5f));   // east wall, 3 m seen
    q.line_axis = Axis::kY;
    q.across_m = 1.8f;
  }
};

TEST(SlamLoopSearch, TheOppositeWallOfACorridorIsAnAliasNotARival) {
  Corridor c;
  // The west wall matched to the old east wall puts the vehicle at 3 with 4 of the
  // winner's 7 m: a rival of 0.57, which refused the true loop before.
  c.p.loop_ignore_alias_rivals = false;
  const LoopMatch before = search_loop(c.q, c.scan, c.map, c.chain, c.p, c.scratch);
  EXPECT_FALSE(before.found);
  EXPECT_NEAR(before.rival_ratio, 4.0f / 7.0f, 1e-4f);
  EXPECT_EQ(before.alias_rivals, 0);
  // Its one line is the winner's too, and the winner has two: an alias.
  c.p.loop_ignore_alias_rivals = true;
  const LoopMatch m = search_loop(c.q, c.scan, c.map, c.chain, c.p, c.scratch);
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.correction_m, -0.8f, 1e-4f);
  EXPECT_EQ(m.lines, 2);
  EXPECT_TRUE(m.both_sides);
  EXPECT_FLOAT_EQ(m.rival_ratio, 0.0f);
  EXPECT_GE(m.alias_rivals, 2);  // the west wall at 3 and the east wall at -1
}

TEST(SlamLoopSearch, ARivalThatExplainsALineTheWinnerDoesNotStillRefuses) {
  // The same corridor and an old wall at x = 6; a 1 m scan line 3 m east fits it only with
  // the vehicle at 3, where the west wall's alias is: that position explains a line the
  // winner at 1 does not (two lines, 5 m against 7 m), so it is a real rival.
  Corridor c;
  c.map.begin_update();
  (void)c.map.integrate(line(Axis::kY, 6.0f, -3.0f, 3.0f, 0), c.p);
  (void)c.map.optimise(c.p);
  (void)c.scan.push_back(scan_line(Axis::kY, 3.0f, -0.5f, 0.5f));
  const LoopMatch m = search_loop(c.q, c.scan, c.map, c.chain, c.p, c.scratch);
  EXPECT_FALSE(m.found);
  EXPECT_NEAR(m.correction_m, -0.8f, 1e-4f);  // the winner is still the true position
  EXPECT_NEAR(m.rival_ratio, 5.0f / 7.0f, 1e-4f);
}

TEST(SlamLoopSearch, ACorrectionFarBeyondTheDriftGatheredSinceTheOldLinesIsRefused) {
  // The corridor's true loop (-0.8 m) after 40 keyframes: measured all the way (the chain
  // gathered 0.005 m/s x sqrt(40 s) = 3 cm of drift: 0.8 m is 25 sigma), or dead-reckoned
  // for 20 of them (0.05 m/s x sqrt(20 s) = 0.22 m: 3.6 sigma, within 5).
  Corridor c;
  ASSERT_FLOAT_EQ(c.p.loop_max_drift_sigmas, 5.0f);
  for (const bool drifted : {false, true}) {
    KeyframeChain chain;
    float var = 0.0f;
    for (uint32_t k = 0; k < 40; ++k) {
      const float g = drifted && k >= 20 ? c.p.unmeasured_growth_mps : c.p.keyframe_measured_growth_mps;
      if (k > 0) var += g * g;
      chain.push(0.0f, 0.0f, var, 0.0f);
    }
    LoopMatch m = search_loop(c.q, c.scan, c.map, chain, c.p, c.scratch);
    ASSERT_TRUE(m.found);
    EXPECT_EQ(m.anchor_seq, 0u);
    gate_by_drift(m, true, var, chain, c.p);
    EXPECT_NEAR(m.drift_sigma_m, std::sqrt(var), 1e-4f);
    EXPECT_EQ(m.found, drifted) << drifted;
    EXPECT_EQ(m.beyond_drift, !drifted);
    // Off (0): no gate.
    SlamParams off = c.p;
    off.loop_max_drift_sigmas = 0.0f;
    LoopMatch n = search_loop(c.q, c.scan, c.map, chain, off, c.scratch);
    gate_by_drift(n, true, var, chain, off);
    EXPECT_TRUE(n.found);
  }
}

TEST(SlamLoopParams, TheTableChecksTheLoopRanges) {
  SlamParams p;
  EXPECT_TRUE(check(p).ok());
  p.loop_search_m = 0.1f;
  EXPECT_FALSE(check(p).ok());
  p = SlamParams{};
  p.loop_min_age_keyframes = 1;
  EXPECT_FALSE(check(p).ok());
  p = SlamParams{};
  p.loop_max_rival_ratio = 1.5f;
  EXPECT_FALSE(check(p).ok());
  p = SlamParams{};
  p.loop_max_drift_sigmas = -1.0f;
  EXPECT_FALSE(check(p).ok());
}

}  // namespace
}  // namespace icam::slam
