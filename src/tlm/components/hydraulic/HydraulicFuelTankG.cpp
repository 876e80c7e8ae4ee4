#include "tlm/components/hydraulic/HydraulicFuelTankG.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

void HydraulicFuelTankG::configure(Configurator& c) {
    c.description("Fuel tank, C-type: gas pressure plus the hydrostatic head of the fuel left");
    c.powerPort("PT", _pT);
    c.input("gx", "acceleration", "m/s2", 9.82, _gx);
    c.input("rhofuel", "Fuel density", "kg/m3", 700.0, _rhofuel);
    c.input("p0", "tank pressure", "Pa", 100000.0, _p0);
    c.input("hf", "fuel in tank height", "m/s2", 5.0, _hf);                     // Hopsan's unit (m)
    c.input("massfuel0", "The intitial fuel mass", "kg/s", 1000.0, _massfuel0); // (kg)
    c.input("massfuelmax", "fuelmass at full tank", "kg", 1000.0, _massfuelmax);
    c.output("massfuel", "Fuel mass", "kg", _massfuel);
    c.output("consfuel", "Consumed fuel mass", "kg", _consfuel);
}

void HydraulicFuelTankG::initialize() {
    _rho = _rhofuel();
    _p0c = _p0();
    _hfc = _hf();
    _m0 = _massfuel0();
    _mMax = _massfuelmax();
    if (!(_mMax > 0.0)) fail("massfuelmax must be positive, got {}", _mMax);
    _consumed = _consfuel.get();
    _delayed = (-2.0 * _consumed + _timestep * _pT.q() * _rho) / 2.0;
}

// consfuel = integral of -rho q (trapezoidal; q is positive into the tank), limited to
// [0, massfuel0 + 0.0001]; massfuel = massfuel0 - consfuel; c = (p0 + gx rho hf massfuel/
// massfuelmax) while fuel is left (massfuel > 0), else 0; Zc = 0. Hopsan's one Newton equation
// is linear with a unit Jacobian: its first iteration is this closed form, the second stays.
void HydraulicFuelTankG::step(double) {
    const double q = _pT.q();
    _consumed = limit(-(_timestep * q * _rho) / 2.0 - _delayed, 0.0, 0.0001 + _m0);
    _delayed = (-2.0 * _consumed + _timestep * q * _rho) / 2.0;
    const double mass = -_consumed + _m0;
    const double h = (_hfc * mass) / _mMax;
    _pT.c() = (_p0c + _gx() * h * _rho) * onPositive(mass);
    _pT.Zc() = 0.0;
    _massfuel.set(mass);
    _consfuel.set(_consumed);
}

} // namespace koppla::tlm
