// Large-angle rotation kinematics (docs/time_domain.md "Kinematics").

#include "seaway/engine/geometry/rigid_body.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "seaway/kernels/error.hpp"

namespace seaway::engine {

namespace {

// sin and cos of the three angles, computed once.
struct Trig {
  double cf, sf, ct, st, cp, sp;
  explicit Trig(const EulerAngles& a)
      : cf(std::cos(a[0])),
        sf(std::sin(a[0])),
        ct(std::cos(a[1])),
        st(std::sin(a[1])),
        cp(std::cos(a[2])),
        sp(std::sin(a[2])) {}
};

Eigen::Matrix3d rotation_of(const Trig& c) {
  Eigen::Matrix3d r;
  r << c.cp * c.ct, c.cp * c.st * c.sf - c.sp * c.cf, c.cp * c.st * c.cf + c.sp * c.sf,  //
      c.sp * c.ct, c.sp * c.st * c.sf + c.cp * c.cf, c.sp * c.st * c.cf - c.cp * c.sf,   //
      -c.st, c.ct * c.sf, c.ct * c.cf;
  return r;
}

Eigen::Matrix3d body_rate_map_of(const Trig& c) {
  Eigen::Matrix3d t;
  t << 1.0, 0.0, -c.st,        //
      0.0, c.cf, c.ct * c.sf,  //
      0.0, -c.sf, c.ct * c.cf;
  return t;
}

}  // namespace

Eigen::Matrix3d rotation_matrix(const EulerAngles& angles) {
  return rotation_of(Trig(angles));
}

Eigen::Matrix3d euler_rate_to_body_rate(const EulerAngles& angles) {
  return body_rate_map_of(Trig(angles));
}

Eigen::Vector3d euler_rates(const EulerAngles& angles, const Eigen::Vector3d& body_rate) {
  const double cf = std::cos(angles[0]), sf = std::sin(angles[0]);
  const double ct = std::cos(angles[1]), st = std::sin(angles[1]);
  if (std::abs(ct) < 1e-9) {
    throw NumericalError("Euler-angle kinematics singular at pitch = ±90° (gimbal lock)");
  }
  const double q = body_rate[1], r = body_rate[2];
  return {body_rate[0] + (q * sf + r * cf) * st / ct, q * cf - r * sf, (q * sf + r * cf) / ct};
}

Eigen::Vector3d angular_acceleration(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& body_rate,
                                     const Eigen::Vector3d& moment) {
  const Eigen::Vector3d momentum = inertia * body_rate;
  return inertia.ldlt().solve(moment - body_rate.cross(momentum));
}

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// dT/dt · (φ̇, θ̇, ψ̇) for T of euler_rate_to_body_rate.
Eigen::Vector3d body_rate_drift(const Trig& c, const Eigen::Vector3d& rates) {
  const double cf = c.cf, sf = c.sf, ct = c.ct, st = c.st;
  const double fd = rates[0], td = rates[1], pd = rates[2];
  return {-ct * td * pd, (-sf * fd) * td + (-st * sf * td + ct * cf * fd) * pd,
          (-cf * fd) * td + (-st * cf * td - ct * sf * fd) * pd};
}

}  // namespace

Eigen::Matrix3d euler_rate_to_earth_rate(const EulerAngles& angles) {
  return rotation_matrix(angles) * euler_rate_to_body_rate(angles);
}

Eigen::Vector3d generalised_moment(const EulerAngles& angles, const Eigen::Vector3d& earth_moment) {
  return euler_rate_to_earth_rate(angles).transpose() * earth_moment;
}

RigidBody::RigidBody(const RigidBodyInertia& body)
    : body_(body),
      inertia_origin_(body.inertia + body.mass * (body.centre.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                  body.centre * body.centre.transpose())) {}

void RigidBody::terms(const EulerAngles& angles, const RigidVector6& rates, RigidBodyTerms& out,
                      bool kinetic_energy) const {
  const double m = body_.mass;
  const Eigen::Vector3d& g = body_.centre;
  const Trig trig(angles);
  const Eigen::Matrix3d rot = rotation_of(trig);
  const Eigen::Matrix3d t = body_rate_map_of(trig);
  const Eigen::Matrix3d w = rot * t;
  const Eigen::Vector3d r = rot * g;
  // M: the lower-left block is the transpose of the upper-right one (m Wᵀ[r×] = (−m [r×] W)ᵀ).
  const Eigen::Matrix3d coupling = -m * skew(r) * w;
  out.mass.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  out.mass.topRightCorner<3, 3>() = coupling;
  out.mass.bottomLeftCorner<3, 3>() = coupling.transpose();
  out.mass.bottomRightCorner<3, 3>() = t.transpose() * inertia_origin_ * t;
  const Eigen::Vector3d euler = rates.tail<3>();
  const Eigen::Vector3d body_rate = t * euler;
  const Eigen::Vector3d drift = body_rate_drift(trig, euler);  // a_b = Ṫ q̇_a (body axes)
  out.coriolis.head<3>() = m * (rot * (drift.cross(g) + body_rate.cross(body_rate.cross(g))));
  out.coriolis.tail<3>() = t.transpose() * (inertia_origin_ * drift + body_rate.cross(inertia_origin_ * body_rate));
  out.kinetic_energy = kinetic_energy ? 0.5 * rates.dot(out.mass * rates) : 0.0;
  out.rotation = rot;
  out.earth_rate = w;
  out.body_rate = body_rate;
}

RigidBodyTerms rigid_body_terms(const RigidBodyInertia& body, const EulerAngles& angles, const RigidVector6& rates) {
  RigidBodyTerms out;
  RigidBody(body).terms(angles, rates, out);
  return out;
}

RigidMatrix6 rigid_body_mass_matrix(const RigidBodyInertia& body, const EulerAngles& angles) {
  return rigid_body_terms(body, angles, RigidVector6::Zero()).mass;
}

}  // namespace seaway::engine
