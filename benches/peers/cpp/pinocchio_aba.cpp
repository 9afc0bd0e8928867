// Pinocchio's articulated-body algorithm (`pinocchio::aba`) on the systems of
// the peers harness, behind a C ABI for the Rust benchmark and agreement test
// (src/lib.rs, `cfg(pinocchio)`). Compiled by build.rs with `cc` at -O3
// against the `pin` wheel's headers and its libpinocchio_default (the
// wheel's explicit template instantiations: PINOCCHIO_ENABLE_TEMPLATE_
// INSTANTIATION, as its CMake target sets), Eigen from `cmeel-eigen`.
//
// Each `kpin_*_udot` takes kanegen's argument layout (q, u, inputs) and
// returns kanegen's u̇: it converts the state to Pinocchio's (relative joint
// angles; position + quaternion), builds the joint torques or external
// forces, runs `aba()`, and maps the joint accelerations back. Models are
// built once per parameter set (`kpin_*_new`), outside the timed call.
//
// - n-link cart (models/src/nlink.rs): a prismatic-x joint (the cart, point
//   mass m0) then n revolute-z joints, each carrying a point mass m at
//   (0, -l, 0); kanegen's angles are absolute, Pinocchio's relative:
//   θ_1 = q_1, θ_i = q_i − q_{i−1}, and u̇ is the running sum of θ̈.
// - rigid body (models/src/rigid_body.rs): one free-flyer joint; the
//   applied force and moment are an external force in the body frame.
// - MGA with its segments locked (models/src/mga.rs with Δ̇ = Δ̈ = 0): one
//   free-flyer joint carrying the fuselage and the four wing segments at
//   the positions Δ gives (Pinocchio's joint model has no prescribed
//   motion, so Δ is frozen into the body); the aerodynamic force from
//   (D, L, Y) and the angles of attack and sideslip, and the moment
//   (Mx, My, Mz), are an external force at O1 in the body frame.
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/multibody.hpp>

#include <cmath>
#include <exception>
#include <vector>

namespace {

using pinocchio::Data;
using pinocchio::Force;
using pinocchio::Inertia;
using pinocchio::Model;
using pinocchio::SE3;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

enum class Kind { NLink, RigidBody, Mga };

struct Handle {
  Kind kind;
  Model model;
  Data data;
  Eigen::VectorXd q, v, tau;
  pinocchio::container::aligned_vector<Force> fext;
  Handle(Kind k, Model m)
      : kind(k), model(std::move(m)), data(model), q(model.nq), v(model.nv),
        tau(Eigen::VectorXd::Zero(model.nv)), fext(model.njoints, Force::Zero()) {}
};

Inertia point_mass(double m, const Vec3 &at) { return Inertia(m, at, Mat3::Zero()); }

Mat3 rot_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 rot_y(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// position + quaternion of a free-flyer from its origin and R (world ← body)
void set_free_flyer(Eigen::VectorXd &q, const Vec3 &p, const Mat3 &r) {
  q.head<3>() = p;
  Eigen::Quaterniond quat(r);
  q.segment<4>(3) = quat.coeffs();  // x, y, z, w
}

// a Handle of `kind` for the model `build(model)` makes, or null if it throws
template <class Build> void *new_handle(Kind kind, Build build) {
  try {
    Model model;
    build(model);
    return new Handle(kind, std::move(model));
  } catch (const std::exception &) {
    return nullptr;
  }
}

// runs `body`: 0, or 1 if it throws
template <class Body> int guarded(Body body) {
  try {
    body();
    return 0;
  } catch (const std::exception &) {
    return 1;
  }
}

// u̇ of a single free-flyer at origin `p`, attitude `r` (world ← body), body
// velocity `u` and external force `f` (body frame, at the joint)
void free_flyer_udot(Handle &s, const Vec3 &p, const Mat3 &r, const double *u, const Force &f,
                     double *udot) {
  set_free_flyer(s.q, p, r);
  for (int k = 0; k < 6; ++k) s.v[k] = u[k];
  s.fext[1] = f;
  const auto &a = pinocchio::aba(s.model, s.data, s.q, s.v, s.tau, s.fext);
  for (int k = 0; k < 6; ++k) udot[k] = a[k];
}

}  // namespace

extern "C" {

// params: m0, m, l, g
void *kpin_nlink_new(int n, const double *params) {
  return new_handle(Kind::NLink, [&](Model &model) {
    const double m0 = params[0], m = params[1], l = params[2], g = params[3];
    model.gravity.linear(Vec3(0.0, -g, 0.0));
    auto parent = model.addJoint(0, pinocchio::JointModelPX(), SE3::Identity(), "cart");
    model.appendBodyToJoint(parent, point_mass(m0, Vec3::Zero()), SE3::Identity());
    for (int i = 0; i < n; ++i) {
      SE3 place = SE3::Identity();
      if (i > 0) place.translation() = Vec3(0.0, -l, 0.0);
      parent = model.addJoint(parent, pinocchio::JointModelRZ(), place, "link");
      model.appendBodyToJoint(parent, point_mass(m, Vec3(0.0, -l, 0.0)), SE3::Identity());
    }
  });
}

// q = [x, q_1..q_n] (absolute angles), u = [ẋ, u_1..u_n], inputs = [F]
int kpin_nlink_udot(void *h, const double *q, const double *u, const double *inputs,
                    double *udot) {
  return guarded([&] {
    auto &s = *static_cast<Handle *>(h);
    const int nv = s.model.nv;
    s.q[0] = q[0];
    s.v[0] = u[0];
    for (int i = 1; i < nv; ++i) {
      s.q[i] = i == 1 ? q[1] : q[i] - q[i - 1];
      s.v[i] = i == 1 ? u[1] : u[i] - u[i - 1];
    }
    s.tau[0] = inputs[0];
    const auto &a = pinocchio::aba(s.model, s.data, s.q, s.v, s.tau);
    udot[0] = a[0];
    double acc = 0.0;
    for (int i = 1; i < nv; ++i) {
      acc += a[i];
      udot[i] = acc;
    }
  });
}

// params: m, Ixx, Iyy, Izz, Ixy, Iyz, Ixz, g (inertia [[Ixx, −Ixy, −Ixz], …])
void *kpin_rigid_body_new(const double *p) {
  return new_handle(Kind::RigidBody, [&](Model &model) {
    model.gravity.linear(Vec3(0.0, 0.0, p[7]));
    Mat3 inertia;
    inertia << p[1], -p[4], -p[6], -p[4], p[2], -p[5], -p[6], -p[5], p[3];
    auto j = model.addJoint(0, pinocchio::JointModelFreeFlyer(), SE3::Identity(), "body");
    model.appendBodyToJoint(j, Inertia(p[0], Vec3::Zero(), inertia), SE3::Identity());
  });
}

// q = [x, y, z, φ, θ, ψ] (3-2-1: R = Rz(ψ) Ry(θ) Rx(φ)), u = [u, v, w, p, q, r],
// inputs = [X, Y, Z, L, M, N] in the body frame
int kpin_rigid_body_udot(void *h, const double *q, const double *u, const double *inputs,
                         double *udot) {
  return guarded([&] {
    const Force f(Vec3(inputs[0], inputs[1], inputs[2]), Vec3(inputs[3], inputs[4], inputs[5]));
    free_flyer_udot(*static_cast<Handle *>(h), Vec3(q[0], q[1], q[2]),
                    rot_z(q[5]) * rot_y(q[4]) * rot_x(q[3]), u, f, udot);
  });
}

// params: M_F, M_W, Ix, Iy, Iz, I1, I2, I3, g, η, H, L_in, L_out; delta: Δ1..Δ4
void *kpin_mga_locked_new(const double *p, const double *delta) {
  return new_handle(Kind::Mga, [&](Model &model) {
    const double mf = p[0], mw = p[1], g = p[8], eta = p[9], hh = p[10], lin = p[11],
                 lout = p[12];
    model.gravity.linear(Vec3(0.0, -g, 0.0));
    auto j = model.addJoint(0, pinocchio::JointModelFreeFlyer(), SE3::Identity(), "fuselage");
    model.appendBodyToJoint(j, Inertia(mf, Vec3::Zero(), Vec3(p[2], p[3], p[4]).asDiagonal()),
                            SE3::Identity());
    const Mat3 wl = rot_y(eta), wr = rot_y(-eta);
    const Mat3 seg = Vec3(p[5], p[6], p[7]).asDiagonal();
    const Vec3 hx(hh, 0.0, 0.0);
    const Vec3 offsets[4] = {
        hx - (lin + delta[0]) * wl.col(2),
        hx - (lout + delta[0] + delta[1]) * wl.col(2),
        hx + (lin + delta[2]) * wr.col(2),
        hx + (lout + delta[2] + delta[3]) * wr.col(2),
    };
    for (int k = 0; k < 4; ++k) {
      const Mat3 &r = k < 2 ? wl : wr;
      // inertia about the segment's centre, in the body frame
      model.appendBodyToJoint(j, Inertia(mw, Vec3::Zero(), r * seg * r.transpose()),
                              SE3(Mat3::Identity(), offsets[k]));
    }
  });
}

// q = [x, y, z, θ, ψ, φ] (ZYX: R = Rz(θ) Ry(ψ) Rx(φ)), u = [u, v, w, p, q, r],
// inputs = [D, L, Y, Mx, My, Mz]
int kpin_mga_udot(void *h, const double *q, const double *u, const double *inputs,
                  double *udot) {
  return guarded([&] {
    const double alpha = std::atan2(-u[1], u[0]);
    const double beta = std::atan2(u[2], std::sqrt(u[0] * u[0] + u[1] * u[1]));
    const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta),
                 sb = std::sin(beta);
    const double d = inputs[0], l = inputs[1], y = inputs[2];
    const Vec3 f = d * Vec3(-cb * ca, cb * sa, -sb) + l * Vec3(sa, ca, 0.0) +
                   y * Vec3(-sb * ca, sb * sa, cb);
    free_flyer_udot(*static_cast<Handle *>(h), Vec3(q[0], q[1], q[2]),
                    rot_z(q[3]) * rot_y(q[4]) * rot_x(q[5]), u,
                    Force(f, Vec3(inputs[3], inputs[4], inputs[5])), udot);
  });
}

void kpin_free(void *h) { delete static_cast<Handle *>(h); }
}
