// Verifies the box-box contacts that replace MuJoCo 2.2.2's (src/sim/box_contacts.hpp) against
// the case that threw bricks off the curve table: a 200 × 80 × 60 mm brick resting turned 49° on
// a 2.6 × 0.7 m table turned −90° (curved_site.json, brick_1 of the quarter-circle wall): every
// contact is no deeper than the boxes overlap along its normal, the four true corner contacts
// remain, and the brick left to gravity for 2 s stays where it was set down. And a brick flush on
// a brick (the IFC wall's stack bond): four corner contacts, each as deep as the boxes overlap.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "box_contacts.hpp"
#include "mortar/core/pose.hpp"

namespace mortar::sim::internal {
namespace {

// The brick as the quarter-circle wall plans it (yaw 48.75°), 20 µm into the table's top: between 1 and
// 41 µm deep, MuJoCo 2.2.2's collider adds phantom contacts 0.22 m deep, which a brick passes
// through as it settles into the soft contact (about 0.1 mm).
constexpr const char* kModel = R"(<mujoco>
<option timestep="0.004" cone="elliptic" impratio="10"/>
<worldbody>
<geom name="table" type="box" size="1.3 0.35 0.375" pos="1.34 0 0.375" quat="0.7071067812 0 0 -0.7071067812"/>
<body name="brick" pos="1.171709854 -1.034861465 0.77998" quat="0.9108638249 0 0 0.4127070298">
<freejoint/><geom name="brick" type="box" size="0.1 0.04 0.03" mass="1.824"/>
</body>
</worldbody>
</mujoco>)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> load_model() {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string xml = kModel;
  mj_makeEmptyFileVFS(&vfs, "brick.xml", static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, "brick.xml")]));
  char err[500] = "";
  mjModel* m = mj_loadXML("brick.xml", &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  EXPECT_NE(m, nullptr) << err;
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

// The deepest contact between the table (geom 0) and the brick (geom 1) that `collide` reports,
// after checking each against the overlap along its normal when `bounded`.
double deepest_contact(mjfCollision collide, const mjModel* m, const mjData* d, bool bounded, int* count) {
  mjContact con[mjMAXCONPAIR];
  *count = collide(m, d, con, 0, 1, 0.0);
  double deepest = 0.0;
  for (int i = 0; i < *count; ++i) {
    deepest = std::max(deepest, -con[i].dist);
    if (!bounded) continue;
    const double overlap = overlap_along(con[i].frame, d->geom_xpos, d->geom_xmat, m->geom_size, d->geom_xpos + 3,
                                         d->geom_xmat + 9, m->geom_size + 3);
    EXPECT_LE(-con[i].dist, std::max(0.0, overlap) + 1e-6) << "contact " << i << " is deeper than the boxes overlap";
  }
  return deepest;
}

TEST(BoxContacts, OverlapAlongANormalIsTheProjectionsOverlap) {
  const mjtNum I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const mjtNum h1[3] = {0.5, 0.5, 0.5}, h2[3] = {0.1, 0.04, 0.03};
  const mjtNum p1[3] = {0, 0, 0}, p2[3] = {0.2, 0, 0.529};
  const mjtNum z[3] = {0, 0, 1}, x[3] = {1, 0, 0};
  EXPECT_NEAR(overlap_along(z, p1, I, h1, p2, I, h2), 0.001, 1e-12);  // resting 1 mm deep
  EXPECT_NEAR(overlap_along(x, p1, I, h1, p2, I, h2), 0.4, 1e-12);
  // Turned 90° about z, the brick's 0.1 half-length lies along y.
  const mjtNum Rz[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  const mjtNum y[3] = {0, 1, 0};
  EXPECT_NEAR(overlap_along(y, p1, I, h1, p2, Rz, h2), 0.6, 1e-12);
}

TEST(BoxContacts, ATurnedBrickOnALargeTableKeepsOnlyTrueContactsAndStaysPut) {
  auto model = load_model();
  ASSERT_TRUE(model);
  mjModel* m = model.get();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();
  mj_kinematics(m, d);
  const mjfCollision raw = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
  guard_box_contacts();
  guard_box_contacts();  // idempotent: the guard does not wrap itself
  const mjfCollision guarded = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
  ASSERT_NE(guarded, raw) << "the guard was not installed";
  int n_raw = 0, n_guarded = 0;
  const double raw_deepest = deepest_contact(raw, m, d, false, &n_raw);
  // MuJoCo 2.2.2 reports a phantom contact here (0.22 m deep); a later MuJoCo may not.
  if (raw_deepest < 0.01) std::printf("MuJoCo's own box-box collider reports no phantom contact here any more.\n");
  const double guarded_deepest = deepest_contact(guarded, m, d, true, &n_guarded);
  EXPECT_LT(guarded_deepest, 1e-4) << "a phantom contact got through the guard";
  EXPECT_GE(n_guarded, 4) << "the brick's four corner contacts on the table were dropped";

  const Eigen::Vector3d start(d->xpos[3], d->xpos[4], d->xpos[5]);
  while (d->time < 2.0) mj_step(m, d);
  const Eigen::Vector3d end(d->xpos[3], d->xpos[4], d->xpos[5]);
  EXPECT_LT((end - start).norm(), 5e-4) << "the brick moved " << (end - start).norm() * 1000 << " mm";
  const Eigen::Quaterniond q0(0.9108638249, 0, 0, 0.4127070298), q(d->xquat[4], d->xquat[5], d->xquat[6], d->xquat[7]);
  EXPECT_LT(q0.normalized().angularDistance(q), 1e-3) << "the brick turned";
}

TEST(BoxContacts, ABrickFlushOnABrickHasItsFourCornersAtTheOverlapsDepth) {
  const std::string xml = R"(<mujoco><worldbody>
<body name="lower"><freejoint/><geom type="box" size="0.1075 0.05125 0.0325" pos="0.3 1.25 0.7825"/></body>
<body name="upper"><freejoint/><geom type="box" size="0.1075 0.05125 0.0325" pos="0.3 1.25 0.8472"/></body>
</worldbody></mujoco>)";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "flush.xml", static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, "flush.xml")]));
  char err[500] = "";
  std::unique_ptr<mjModel, ModelDeleter> model(mj_loadXML("flush.xml", &vfs, err, sizeof err));
  mj_deleteVFS(&vfs);
  ASSERT_TRUE(model) << err;
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
  mj_kinematics(model.get(), data.get());
  guard_box_contacts();
  mjContact con[mjMAXCONPAIR];
  const int n = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX](model.get(), data.get(), con, 0, 1, 0.0);
  ASSERT_EQ(n, 4) << "a flush bed has four corner contacts";
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(con[i].dist, -0.0003, 1e-9) << "contact " << i << " (the upper brick is 0.3 mm into the lower)";
    EXPECT_NEAR(con[i].frame[2], 1.0, 1e-12) << "the normal points from the first box to the second";
    EXPECT_NEAR(std::abs(con[i].pos[0] - 0.3), 0.1075, 1e-9) << "contact " << i << " is not at a corner";
    EXPECT_NEAR(std::abs(con[i].pos[1] - 1.25), 0.05125, 1e-9) << "contact " << i << " is not at a corner";
  }
}

}  // namespace
}  // namespace mortar::sim::internal
