#pragma once
// Shared set-up for the language-model tests: the shipped scenes, the paper's sentences and
// the programs the paper's Neural Component gave for them (section 4), and plan comparison.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mortar/llm/transport.hpp"
#include "mortar/plan/motion.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session.hpp"
#include "../support/scenes.hpp"

namespace mortar::llm::testing {

// examples/scenes/<name>, through the one loader (tests/support/scenes.hpp).
inline scene::Scene load_scene(const std::string& name) { return mortar::testing::load_example(name); }

inline const char* kPaperWallSaid =
    "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";
inline const char* kPaperWallMoveSaid = "Move the wall 10cm backward.";
inline const char* kPaperBeamsSaid =
    "Place 5 timber beams from Stack_1 onto Assembly_Table. Line them up parallel, evenly spaced, starting "
    "from the left edge.";
inline const char* kPaperBeamsRotateSaid = "Rotate all beams 90 degrees.";

// A transport that answers from a queue and records every request; past its replies, a 500.
class QueueTransport : public Transport {
 public:
  std::vector<HttpReply> replies;
  std::vector<HttpRequest> requests;
  HttpReply post(const HttpRequest& r) override {
    requests.push_back(r);
    if (requests.size() > replies.size()) {
      HttpReply e;
      e.status = 500;
      return e;
    }
    return replies[requests.size() - 1];
  }
};

// An OpenAI-compatible chat reply whose message content is `text`.
inline HttpReply content(const std::string& text) {
  HttpReply r;
  r.status = 200;
  r.body = nlohmann::json{{"choices", {{{"message", {{"role", "assistant"}, {"content", text}}}}}}}.dump();
  return r;
}

// Same placements (object, from, to) and motions (object, step, gripper, TCP, joints).
// The text of every file in a recording directory, concatenated (to look for leaked secrets).
inline std::string all_file_text(const std::filesystem::path& dir) {
  std::string all;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    all += ss.str();
  }
  return all;
}

inline void expect_same_plan(const session::Plan& a, const session::Plan& b) {
  ASSERT_EQ(a.layout.placements.size(), b.layout.placements.size());
  for (std::size_t i = 0; i < a.layout.placements.size(); ++i) {
    const auto& p = a.layout.placements[i];
    const auto& q = b.layout.placements[i];
    EXPECT_EQ(p.object, q.object) << "placement " << i;
    EXPECT_LT(position_error(p.X_W_to, q.X_W_to), 1e-9) << p.object;
    EXPECT_LT(rotation_error(p.X_W_to, q.X_W_to), 1e-9) << p.object;
  }
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    EXPECT_EQ(a.motions[i].object, b.motions[i].object);
    EXPECT_EQ(a.motions[i].step, b.motions[i].step);
    EXPECT_LT(position_error(a.motions[i].X_W_tcp, b.motions[i].X_W_tcp), 1e-9);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(a.motions[i].joints[k], b.motions[i].joints[k], 1e-9);
  }
}

// Every motion within the joint limits and its joints reaching its TCP pose (forward kinematics).
inline void expect_motions_valid(const session::Plan& plan, const scene::Scene& scene, const std::string& where) {
  const robot::Arm arm = plan::make_arm(scene);
  for (const auto& m : plan.motions) {
    ASSERT_TRUE(arm.model().within_limits(m.joints, 1e-9)) << where << ": " << m.object;
    const Pose X = arm.tcp_pose(m.joints);
    ASSERT_LT(position_error(X, m.X_W_tcp), 1e-6) << where << ": " << m.object;
    ASSERT_LT(rotation_error(X, m.X_W_tcp), 1e-6) << where << ": " << m.object;
  }
}

}  // namespace mortar::llm::testing
