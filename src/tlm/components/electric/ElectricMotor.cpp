#include "tlm/components/electric/ElectricMotor.hpp"

namespace koppla::tlm {

void ElectricMotor::configure(Configurator& c) {
    c.description("DC motor (emf constant, armature resistance, friction, inertia), Q-type");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.powerPort("Pmr1", _pm);
    c.input("Ke", "emf constant", "V s/rad", 0.13, _Ke);
    c.input("Ra", "motor resistance", "Resistance", 0.04, _Ra);
    c.input("Tm0", "zero speed friction of motor", "Nm", 0.0, _Tm0);
    c.input("wc", "Friction speed", "rad/s", 1.0, _wc);
    c.input("Bm", "Visc. fric. coeff., motor", "Nms/rad", 0.0012, _Bm);
    c.input("Jm", "Moment of inertia, motor", "MomentOfInertia", 1.0, _Jm);
    c.output("tormg", "Generated motor torque", "Nm", _tormg);
    c.output("Pin", "Input power", "W", _Pin);
    c.output("Pout", "Output power", "W", _Pout);
}

void ElectricMotor::initialize() {
    _k = {_Ke(), _Ra(), _Tm0(), _wc(), _Bm(), _Jm(), 0.0, 0.0, 0.0};
    if (!(_k.Ra > 0.0)) fail("Ra must be positive, got {}", _k.Ra);
    if (!(_k.Jm > 0.0)) fail("Jm must be positive, got {}", _k.Jm);
    if (!(_k.wc > 0.0)) fail("wc must be positive, got {}", _k.wc);
    _motor.initialize(_p1, _p2, _pm, _k, 1.0, _timestep);
}

void ElectricMotor::step(double) {
    if (!_motor.step(_p1, _p2, _pm, _k, 1.0)) fail("singular Jacobian");
    const double w = _motor.w(), i2 = _motor.i2();
    _tormg.set(i2 * _k.Ke - _k.Bm * w - _k.Tm0 * _motor.limitedSpeed(_k.wc));
    _Pin.set(i2 * (_motor.u1() - _motor.u2()));
    _Pout.set(_motor.T() * w);
}

} // namespace koppla::tlm
