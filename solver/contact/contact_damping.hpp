// Normal dash-pot from a restitution coefficient.
//
// The dash-pot c = 2 zeta sqrt(m_eff k) acts with the current slope k. It is clamped so that it never
// turns a repulsive contact attractive (F_n >= 0): the contact then ends when the force, not the
// overlap, reaches zero. For a linear spring-dashpot with that clamp Schwager & Poeschel (Granular
// Matter 9 (2007) 465) give, with beta = zeta omega_0, omega = omega_0 sqrt(1 - zeta^2):
//   t_c = (pi - atan2(2 beta omega, omega^2 - beta^2)) / omega,   e = exp(-beta t_c).
// zeta_from_restitution inverts that, so a shell-only impact comes out at exactly the input e
// (the textbook zeta = -ln e / sqrt(pi^2 + ln^2 e) ignores the clamp and gives e = 0.55 for 0.5).
#pragma once

namespace gsdem {

// Lowest restitution a clamped linear dash-pot reaches while under-damped (zeta -> 1): exp(-2).
constexpr double kMinRestitution = 0.1354;

double clamped_contact_time(double zeta, double omega0);     // s, omega0 = sqrt(k / m_eff)
double restitution_from_zeta(double zeta);                   // dimensionless
double zeta_from_restitution(double restitution);            // throws outside (kMinRestitution, 1]

}  // namespace gsdem
