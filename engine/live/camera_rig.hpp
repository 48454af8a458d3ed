#pragma once
// The viewer's own camera, moved by the mouse and keys: orbit about a target (left drag,
// wheel to dolly), or fly (right button held: the mouse looks, W/A/S/D/Q/E move). It starts
// from a camera of the file (or the default camera) and keeps that camera's lens: type,
// field of view or magnification, near and far planes.
#include <glm/ext/vector_double3.hpp>

#include "scene/scene.hpp"

namespace tessera::live {

class CameraRig {
public:
    // Looks as `start` does, orbiting the point of `bounds`'s centre at its distance along
    // the view direction.
    CameraRig(const Camera& start, const Bounds& bounds);

    void orbit(double dx_pixels, double dy_pixels);  // yaw and pitch about the target
    void dolly(double wheel_steps);                  // toward (>0) or away from the target
    void look(double dx_pixels, double dy_pixels);   // turn in place
    void move(const glm::dvec3& local, double seconds);  // x right, y up, z back (camera axes)

    Camera camera() const;

private:
    glm::dvec3 forward() const;

    Camera lens_;
    glm::dvec3 target_{0.0};
    double yaw_ = 0.0, pitch_ = 0.0, distance_ = 1.0;  // radians; the eye is target - forward * distance
    double speed_ = 1.0;                               // metres per second when flying: a tenth of the scene per second
};

}  // namespace tessera::live
