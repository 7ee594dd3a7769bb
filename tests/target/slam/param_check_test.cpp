// The parameter tables' checks: the defaults pass, a bad value is named.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "target/heading/param_check.h"
#include "target/slam/param_check.h"

namespace icam {
namespace {

TEST(SlamParamCheck, DefaultsPass) {
  EXPECT_TRUE(slam::check(slam::SlamParams{}).ok()) << slam::check(slam::SlamParams{}).field;
  EXPECT_TRUE(heading::check(heading::HeadingParams{}).ok())
      << heading::check(heading::HeadingParams{}).field;
  EXPECT_TRUE(slam::check(slam::ScanTranslationParams{}).ok())
      << slam::check(slam::ScanTranslationParams{}).field;
}

TEST(SlamParamCheck, BadValuesAreNamed) {
  slam::SlamParams s;
  s.cluster_gap_m = NAN;
  EXPECT_EQ(slam::check(s).error, slam::ParamError::kNotFinite);
  EXPECT_EQ(std::string(slam::check(s).field), "slam.cluster_gap_m");
  s = {};
  s.split_threshold_m = 0.5f;
  EXPECT_EQ(slam::check(s).error, slam::ParamError::kOutOfRange);
  EXPECT_EQ(std::string(slam::check(s).field), "slam.split_threshold_m");
  s = {};
  s.tolerance_rad[3] = s.tolerance_rad[2] * 1.5f;  // rising: not the paper's fig. 7
  EXPECT_EQ(slam::check(s).error, slam::ParamError::kInconsistent);
  EXPECT_EQ(std::string(slam::check(s).field), "slam.tolerance_points");
  s = {};
  s.prediction = static_cast<slam::Prediction>(7);
  EXPECT_EQ(std::string(slam::check(s).field), "slam.prediction");
  s = {};
  s.motion_prior_error_per_m = 1.5f;  // a prior wrong by more than its own move
  EXPECT_EQ(slam::check(s).error, slam::ParamError::kOutOfRange);
  EXPECT_EQ(std::string(slam::check(s).field), "slam.motion_prior_error_per_m");
  s = {};
  s.see_through_min_rays = 0;  // any line would go on no evidence
  EXPECT_EQ(std::string(slam::check(s).field), "slam.see_through_min_rays");
  s = {};
  s.see_through_margin_m = 0.01f;  // inside the range noise
  EXPECT_EQ(std::string(slam::check(s).field), "slam.see_through_margin_m");

  slam::ScanTranslationParams t;
  t.max_range_m = 13.0f;  // beyond the histogram's 12 m at 5 cm bins
  EXPECT_EQ(slam::check(t).error, slam::ParamError::kOutOfRange);
  EXPECT_EQ(std::string(slam::check(t).field), "scan_translation.max_range_m");

  heading::HeadingParams h;
  h.rotation_search_rad = 3.14159265f / 2.0f;  // the rotation histogram's period is 180 deg
  EXPECT_EQ(std::string(heading::check(h).field), "heading.rotation_search_rad");
  h = {};
  h.min_quality = 1.5f;
  EXPECT_EQ(heading::check(h).error, heading::ParamError::kOutOfRange);
  EXPECT_EQ(std::string(heading::check(h).field), "heading.min_quality");
  h = {};
  h.run_max_deviation_rad = 2.0f * 3.14159265f / 180.0f;
  h.run_inlier_rad = 3.0f * 3.14159265f / 180.0f;  // both in range, the second pass wider
  EXPECT_EQ(heading::check(h).error, heading::ParamError::kInconsistent);
}

}  // namespace
}  // namespace icam
