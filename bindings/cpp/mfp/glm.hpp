// mfp C++ binding: conversions to and from GLM. Opt-in: include it after your own GLM setup
// (GLM_FORCE_* macros), as <mfp/glm.hpp>.
//
// To GLM is exact for double (every Q16.16 value is a double) and rounds to nearest for float.
// From GLM rounds to nearest, ties away from zero, and saturates (NaN -> 0), by the library's
// bit-exact conversion: the same float gives the same Fixed on every client. Quaternions keep
// their meaning: mfp stores x, y, z, w; GLM's constructor takes w first, so these convert by
// component name, never by position.
#ifndef MFP_CPP_GLM_HPP
#define MFP_CPP_GLM_HPP

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "values.hpp"

namespace mfp {

inline glm::vec3 to_vec3(const mfp_vec3 &v) noexcept {
    return glm::vec3(mfp_fixed_to_float(v.x), mfp_fixed_to_float(v.y), mfp_fixed_to_float(v.z));
}
inline glm::dvec3 to_dvec3(const mfp_vec3 &v) noexcept {
    return glm::dvec3(mfp_fixed_to_double(v.x), mfp_fixed_to_double(v.y), mfp_fixed_to_double(v.z));
}
inline glm::quat to_quat(const mfp_quat &q) noexcept {
    glm::quat r;
    r.x = mfp_fixed_to_float(q.x), r.y = mfp_fixed_to_float(q.y), r.z = mfp_fixed_to_float(q.z);
    r.w = mfp_fixed_to_float(q.w);
    return r;
}
inline glm::dquat to_dquat(const mfp_quat &q) noexcept {
    glm::dquat r;
    r.x = mfp_fixed_to_double(q.x), r.y = mfp_fixed_to_double(q.y), r.z = mfp_fixed_to_double(q.z);
    r.w = mfp_fixed_to_double(q.w);
    return r;
}

template <glm::qualifier Q>
Vec3 from_glm(const glm::vec<3, float, Q> &v) noexcept {
    return Vec3::from_float(v.x, v.y, v.z);
}
template <glm::qualifier Q>
Vec3 from_glm(const glm::vec<3, double, Q> &v) noexcept {
    return Vec3::from_double(v.x, v.y, v.z);
}
template <glm::qualifier Q>
Quat from_glm(const glm::qua<float, Q> &q) noexcept {
    return Quat(Fixed::from_float(q.x), Fixed::from_float(q.y), Fixed::from_float(q.z), Fixed::from_float(q.w));
}
template <glm::qualifier Q>
Quat from_glm(const glm::qua<double, Q> &q) noexcept {
    return Quat(Fixed::from_double(q.x), Fixed::from_double(q.y), Fixed::from_double(q.z), Fixed::from_double(q.w));
}

}  // namespace mfp

#endif
