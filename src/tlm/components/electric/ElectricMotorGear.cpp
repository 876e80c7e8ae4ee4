#include "tlm/components/electric/ElectricMotorGear.hpp"

namespace koppla::tlm {

void ElectricMotorGear::configure(Configurator& c) {
    c.description("DC motor with gearbox, gear friction and load inertia, Q-type");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.powerPort("Pmr1", _pm);
    c.input("gearRatio", "gearing w1/w2", "", 1.0, _gearRatio);
    c.input("Ke", "emf constant", "V/rpm", 0.13, _Ke); // Hopsan's unit string; used as V s/rad
    c.input("Ra", "motor resistance", "Resistance", 0.04, _Ra);
    c.input("Tm0", "zero speed friction of motor", "Nm", 0.0, _Tm0);
    c.input("wc", "Friction speed (for numerics)", "rad/s", 1.0, _wc);
    c.input("Bm", "Visc. fric. coeff., motor", "Nms/rad", 0.0012, _Bm);
    c.input("Jm", "Moment of inertia, motor", "MomentOfInertia", 0.1, _Jm);
    c.input("BL", "Visc. fric. coeff., load", "Nms/rad", 0.0, _BL);
    c.input("JL", "Moment of inertia, motor", "MomentOfInertia", 1.0, _JL);
    c.input("myfric", "friction. coeff. of gear (at output)", "", 0.01, _myfric);
    c.output("wm", "motor speed", "rad/s", _wm);
    c.output("tormg", "Generated motor torque", "Nm", _tormg);
    c.output("Pin", "Input power", "W", _Pin);
    c.output("Pout", "Output power", "W", _Pout);
}

void ElectricMotorGear::initialize() {
    _k = {_Ke(), _Ra(), _Tm0(), _wc(), _Bm(), _Jm(), _BL(), _JL(), _myfric()};
    if (!(_k.Ra > 0.0)) fail("Ra must be positive, got {}", _k.Ra);
    if (!(_k.JL + _gearRatio() * _gearRatio() * _k.Jm > 0.0))
        fail("the inertia JL + gearRatio^2 Jm must be positive");
    if (!(_k.wc > 0.0)) fail("wc must be positive, got {}", _k.wc);
    _motor.initialize(_p1, _p2, _pm, _k, _gearRatio(), _timestep);
}

void ElectricMotorGear::step(double) {
    const double g = _gearRatio();
    if (!_motor.step(_p1, _p2, _pm, _k, g)) fail("singular Jacobian");
    const double w = _motor.w(), i2 = _motor.i2();
    _wm.set(g * w);
    // Hopsan's expression: the motor's viscous loss at the motor speed g w; no gear friction.
    _tormg.set(i2 * _k.Ke - _k.Bm * g * w - _k.Tm0 * _motor.limitedSpeed(_k.wc));
    _Pin.set(i2 * (_motor.u1() - _motor.u2()));
    _Pout.set(_motor.T() * w);
}

} // namespace koppla::tlm
