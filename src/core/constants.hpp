// Physical and mathematical constants, in one place. SI units.
#pragma once

namespace conepen {

inline constexpr double kPi = 3.14159265358979323846;
// Standard gravity as the paper's simulations and conepen's engine use it [m/s^2]; the
// engine's gravity vector, the preparation's settling times, the sandpile's time scale, the
// LIGGGHTS decks and the models' default all take it from here.
inline constexpr double kGravity = 9.81;

}  // namespace conepen
