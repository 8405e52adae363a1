#include <gtest/gtest.h>

#include "core/job.h"
#include "core/run.h"

namespace ss {
namespace {

bool Mentions(const std::vector<std::string>& errors, const std::string& key) {
  for (const auto& e : errors)
    if (e.rfind(key + ":", 0) == 0) return true;
  return false;
}

TEST(ValidateJob, PaperDefaultsAreValid) {
  JobDef job;
  job.steps = 10;
  EXPECT_TRUE(ValidateJob(ResolveCounts(job)).empty());
}

TEST(ValidateJob, EachBadFieldIsNamed) {
  auto errors_for = [](auto change) {
    JobDef job;
    job.steps = 10;
    job = ResolveCounts(job);
    change(job);
    return ValidateJob(job);
  };
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.mu_d_pb = 0.5, j.mu_s_pb = 0.4; }), "mu_d_pb"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) {
                         j.mu_s_pb = -1;
                         j.mu_d_pb = -2;
                       }),
                       "mu_s_pb"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.method.dt = 0; }), "dt"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.method.dt = -0.1; }), "dt"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.steps = 0; }), "steps"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.method.velocity_iterations = 0; }), "velocity_iterations"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.method.record_interval = -5; }), "record_interval"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.method.radial_stiffness = 0; }), "radial_stiffness"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) {
                         j.phi = 0.9;
                         j.counts = {};
                         j = ResolveCounts(j);
                       }),
                       "phi"));
  EXPECT_TRUE(Mentions(errors_for([](JobDef& j) { j.cell.inner.side = -1; }), "cell.inner"));
}

}  // namespace
}  // namespace ss
