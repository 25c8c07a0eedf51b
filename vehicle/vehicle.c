/* The one external definition of each law of vehicle.h (C99 inline semantics): what a call
 * that the compiler does not inline, or a caller that takes a law's address, links to. */
#include "vehicle.h"

extern inline double vehicle_tire_force(double kt, cfg_tire law, double delta);
extern inline double vehicle_tire_stiffness(double kt, cfg_tire law, double delta);
extern inline double vehicle_tire_energy(double kt, cfg_tire law, double delta);
extern inline double vehicle_torsion_torque(double k, double c, double phi, double phid);
extern inline double vehicle_torsion_spring(double k, double phi);
extern inline double vehicle_torsion_damper(double c, double phid);
extern inline double vehicle_torsion_energy(double k, double phi);
extern inline int vehicle_recoil_piece(const cfg_ext_load *l, double t);
extern inline double vehicle_recoil_piece_force(const cfg_ext_load *l, int piece, double t);
extern inline double vehicle_recoil_force_in(const cfg_ext_load *l, double t, double t_piece);
extern inline double vehicle_recoil_force(const cfg_ext_load *l, double t);
extern inline double vehicle_recoil_impulse(const cfg_ext_load *l);
extern inline double vehicle_recoil_next_corner(const cfg_ext_load *l, double t, double eps_s);
extern inline double vehicle_recoil_impulse_to(const cfg_ext_load *l, double t);
extern inline double vehicle_hydrogas_gas_force(const cfg_hydrogas *g, double x);
extern inline double vehicle_hydrogas_gas_stiffness(const cfg_hydrogas *g, double x);
extern inline double vehicle_hydrogas_damper_force(const cfg_hydrogas *g, double ldot);
extern inline double vehicle_hydrogas_force(const cfg_hydrogas *g, double x, double ldot);
extern inline double vehicle_hydrogas_energy(const cfg_hydrogas *g, double x);
