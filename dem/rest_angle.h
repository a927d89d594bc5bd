#pragma once

// The steepest plane a sphere rests on, in closed form (docs/dem.md, "Blade tops"): a sphere on a
// plane tilted by a carries m g sin a along the plane at its contact, and the contact's normal
// force is m g cos a plus what an adhesion adds, `boost` m g. It stays while that
// tangential force is within `coefficient` times the normal force: mu for sliding; for
// rolling, the torque the contact must carry (the tangential force times R) within
// mu_r R* times the normal force, i.e. coefficient mu_r R* / R (R* = R on a wall; Bullet:
// its rolling lever arm over R). The plane is the steepest a for which
// sin a <= c (cos a + b): a = atan c + asin(c b / sqrt(1 + c^2)).

namespace sampleline::dem {

/// The steepest tilt (rad, from the horizontal) at which the sphere stays; pi when it stays
/// however the plane is turned (c b >= sqrt(1 + c^2)). @throws std::invalid_argument on
/// c < 0 or b < 0.
double RestAngleRad(double coefficient, double boost);

}  // namespace sampleline::dem
