#include "live/camera_rig.hpp"

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace tessera::live {
namespace {

constexpr double kRadiansPerPixel = 0.005;
constexpr double kMaxPitch = 1.55;  // just short of straight up or down, where yaw is undefined

}  // namespace

CameraRig::CameraRig(const Camera& start, const Bounds& bounds) : lens_(start) {
    const glm::dvec3 eye(start.world[3]);
    const glm::dvec3 fwd = -glm::normalize(glm::dvec3(start.world[2]));
    yaw_ = std::atan2(fwd.x, -fwd.z);
    pitch_ = std::asin(std::clamp(fwd.y, -1.0, 1.0));
    const glm::dvec3 centre = bounds.empty() ? eye + fwd : glm::dvec3(bounds.min + bounds.max) * 0.5;
    const double size = bounds.empty() ? 1.0 : glm::length(glm::dvec3(bounds.max - bounds.min));
    distance_ = std::max(glm::dot(centre - eye, fwd), 1e-3 * size + 1e-6);
    target_ = eye + fwd * distance_;
    speed_ = std::max(size * 0.25, 1e-3);
}

glm::dvec3 CameraRig::forward() const {
    return {std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), -std::cos(yaw_) * std::cos(pitch_)};
}

void CameraRig::orbit(double dx, double dy) {
    yaw_ += dx * kRadiansPerPixel;
    pitch_ = std::clamp(pitch_ - dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void CameraRig::dolly(double steps) { distance_ = std::max(distance_ * std::pow(0.9, steps), 1e-4); }

void CameraRig::look(double dx, double dy) {
    const glm::dvec3 eye = target_ - forward() * distance_;
    orbit(dx, dy);
    target_ = eye + forward() * distance_;
}

void CameraRig::move(const glm::dvec3& local, double seconds) {
    const glm::dvec3 f = forward();
    const glm::dvec3 right = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up = glm::cross(right, f);
    target_ += (right * local.x + up * local.y - f * local.z) * (speed_ * seconds);
}

Camera CameraRig::camera() const {
    Camera c = lens_;
    const glm::dvec3 f = forward();
    const glm::dvec3 eye = target_ - f * distance_;
    // camera-to-world: the inverse of lookAt (glTF cameras look down their local -Z, +Y up).
    c.world = glm::inverse(glm::lookAt(eye, target_, glm::dvec3(0, 1, 0)));
    c.name = "viewer (" + lens_.name + ")";
    return c;
}

}  // namespace tessera::live
