// @brief PlannerSession in the background (the walkthrough's setting), CPU only: a job held at a
// gate the test controls shows that the frame thread's calls never wait for it and keep showing
// the last accepted state, that its outcome lands at the next poll(), that asking for a change
// meanwhile is refused, and that destroying the session mid-job is clean (ASan/UBSan build).
#include <gtest/gtest.h>

#include "assets/analysis/planner.hpp"
#include "job_gate.hpp"
#include "panel/planner_session.hpp"
#include "ptf/analytic_layers.hpp"
#include "test_scenes.hpp"

using namespace wifixr;

namespace {

// Two analytic networks over a 400 m square at 5 m: the planner's jobs are quick.
struct Fixture {
  assets::Scene scene = test::make_test_scene({}, 200.0f);
  ptf::WifiLayers layers = ptf::make_analytic_layers(
      {{"alpha/ch6", 6, {1, 0, 0}, {{{-60.0f, 0.0f}}}}, {"beta/ch1", 1, {0, 0, 1}, {{{70.0f, 40.0f}}}}},
      {-200.0f, -200.0f}, {200.0f, 200.0f}, 5.0f);
};

app::PlannerSessionOptions background() {
  app::PlannerSessionOptions o;
  o.background = true;
  return o;
}

app::PlannerSessionOptions gated(test::JobGate& gate) {
  app::PlannerSessionOptions o;
  o.background = true;
  o.before_job = [&gate](std::stop_token stop) { gate.pass(stop); };
  return o;
}

}  // namespace

TEST(PlannerSessionBackground, AWhatIfComputesOnTheWorkerAndLandsAtTheNextPoll) {
  Fixture f;
  test::JobGate gate;
  gate.open = false;
  app::PlannerSession s(f.scene, f.layers, gated(gate));
  EXPECT_FALSE(s.ensure()) << "the fit is a job: not ready at once";
  gate.wait_entered(1);
  ASSERT_FALSE(gate.ran_inline) << "the fit ran on the calling thread";
  EXPECT_TRUE(s.computing());
  EXPECT_EQ(s.computing_what(), "fitting access points");
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(s.poll()) << "poll() applies nothing while the fit is held";
  EXPECT_FALSE(s.ready());
  EXPECT_EQ(s.metrics(), nullptr);
  gate.set_open(true);
  s.wait_for_job();
  EXPECT_FALSE(s.ready()) << "an ended job's outcome waits for the frame boundary (poll)";
  EXPECT_TRUE(s.poll());
  ASSERT_TRUE(s.ready()) << s.message();
  EXPECT_FALSE(s.computing());
  EXPECT_TRUE(s.ensure());
  const std::string before = s.summary();
  const auto outcomes = s.outcomes();

  gate.set_open(false);
  ASSERT_TRUE(s.apply_text("disable alpha/ch6")) << s.message();
  gate.wait_entered(2);
  ASSERT_FALSE(gate.ran_inline);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(s.poll());
  EXPECT_TRUE(s.computing());
  EXPECT_EQ(s.computing_what(), "alpha/ch6 disabled");
  EXPECT_EQ(s.summary(), before) << "the last accepted metrics stay shown";
  EXPECT_TRUE(s.changes().empty());
  EXPECT_FALSE(s.take_volume_layers());
  EXPECT_EQ(s.outcomes(), outcomes);
  // One job at a time: a change asked for meanwhile is refused and changes nothing.
  EXPECT_FALSE(s.apply_text("disable beta/ch1"));
  EXPECT_TRUE(s.last_failed());
  EXPECT_NE(s.message().find("still computing 'alpha/ch6 disabled'"), std::string::npos) << s.message();
  EXPECT_EQ(gate.entered_now(), 2) << "the refused change started no job";

  gate.set_open(true);
  s.wait_for_job();
  EXPECT_TRUE(s.poll());
  EXPECT_FALSE(s.computing());
  EXPECT_FALSE(s.last_failed()) << s.message();
  ASSERT_EQ(s.changes().size(), 1u);
  EXPECT_NE(s.summary(), before);
  EXPECT_NE(s.message().find("alpha/ch6 disabled: covered"), std::string::npos) << s.message();
  auto volume = s.take_volume_layers();
  ASSERT_TRUE(volume);
  ASSERT_EQ(volume->networks.size(), 1u);
  EXPECT_EQ(volume->networks[0].name, "beta/ch1");
  EXPECT_FALSE(s.poll()) << "one outcome per job";
}

TEST(PlannerSessionBackground, RefusalsAndFailuresSayWhyAfterTheirJob) {
  Fixture f;
  app::PlannerSession s(f.scene, f.layers, background());
  s.ensure();
  s.wait_for_job();
  ASSERT_TRUE(s.poll());
  ASSERT_TRUE(s.ready()) << s.message();
  EXPECT_TRUE(s.apply_text("disable nosuch/ch6")) << "the job starts; its refusal comes with it";
  s.wait_for_job();
  EXPECT_TRUE(s.poll());
  EXPECT_TRUE(s.last_failed());
  EXPECT_NE(s.message().find("unknown network 'nosuch/ch6'"), std::string::npos) << s.message();
  EXPECT_TRUE(s.changes().empty());
  EXPECT_FALSE(s.take_volume_layers());

  // A planner that cannot be made (its layers file is missing): the fit's job says so.
  Fixture g;
  g.scene.manifest.layers = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / "no-such-dir" / "wifi.layers";
  app::PlannerSession broken(g.scene, g.layers, background());
  EXPECT_FALSE(broken.ensure());
  broken.wait_for_job();
  EXPECT_TRUE(broken.poll());
  EXPECT_FALSE(broken.ready());
  EXPECT_FALSE(broken.computing());
  EXPECT_TRUE(broken.last_failed());
  EXPECT_NE(broken.message().find("no-such-dir"), std::string::npos) << broken.message();
  EXPECT_FALSE(broken.ensure()) << "tried once";
  EXPECT_FALSE(broken.apply_text("disable alpha/ch6"));
}

// Quitting mid-job: the destructor asks the running job to stop and waits for it; the job sees
// the request, drops its outcome and touches nothing of the session afterwards.
TEST(PlannerSessionBackground, DestroyedMidJobStopsCleanly) {
  Fixture f;
  test::JobGate gate;
  gate.open = false;
  {
    app::PlannerSession s(f.scene, f.layers, gated(gate));
    EXPECT_FALSE(s.ensure());
    gate.wait_entered(1);
    EXPECT_TRUE(s.computing());
  }
  EXPECT_FALSE(gate.ran_inline);
  EXPECT_TRUE(gate.saw_stop) << "the held job was told to stop by the destructor";
  // And with a what-if really computing (not held) when the session goes.
  gate.set_open(true);
  {
    app::PlannerSession s(f.scene, f.layers, gated(gate));
    s.ensure();
    s.wait_for_job();
    ASSERT_TRUE(s.poll());
    ASSERT_TRUE(s.apply_text("channel alpha/ch6 1"));
  }
  EXPECT_GE(gate.entered_now(), 2);  // the what-if may be dropped from the queue before it starts
}
