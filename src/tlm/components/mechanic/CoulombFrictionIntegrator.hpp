#pragma once
// A damped double integrator with Coulomb friction (Hopsan's
// DoubleIntegratorWithDampingAndCoulombFriction), shared by the translational and rotational
// masses with Coulomb friction (docs/components/MechanicTranslationalMassWithCoulombFriction.md).
// All quantities are per unit mass: u = net force / m, us = f_s / m, uk = f_k / m, w0 = b dt / m.
//
// Three states. Sticking: nothing is integrated; when |u| >= us the state changes to sliding in
// that direction, and integration starts on the next step. Sliding with sign s: the effective
// input is ue = u - s uk and
//   v[k] = (2 - w0)/(2 + w0) v[k-1] + dt/(2 + w0) (ue + ue[k-1]),  x[k] = x[k-1] + dt/2 (v[k] +
//   v[k-1]),
// unless that v[k] would change sign: then v = 0, x is kept and the state is sticking. As in
// Hopsan, ue[k-1] keeps its last sliding value while the mass sticks, and the integrator always
// starts sticking (whatever the start velocity).

namespace koppla::tlm {

class CoulombFrictionIntegrator {
  public:
    void initialize(double dt, double w0, double us, double uk, double u0, double x0, double v0) {
        _dt = dt;
        _w0 = w0;
        _us = us;
        _uk = uk;
        _u = u0;
        _x = x0;
        _v = v0;
        _direction = 0;
    }
    // Restarts the history (end stops); the sliding state is kept.
    void initializeValues(double u0, double x0, double v0) {
        _u = u0;
        _x = x0;
        _v = v0;
    }
    void setDamping(double w0) { _w0 = w0; }
    void setFriction(double us, double uk) {
        _us = us;
        _uk = uk;
    }

    void integrate(double u) {
        if (_direction == 0) {
            if (u >= _us)
                _direction = 1;
            else if (u <= -_us)
                _direction = -1;
            return;
        }
        // The input that would make the next velocity exactly zero.
        const double uStop = -(2.0 - _w0) / _dt * _v - _u;
        const double ue = _direction > 0 ? u - _uk : u + _uk;
        if ((_direction > 0 && uStop > ue) || (_direction < 0 && uStop < ue)) {
            _v = 0.0; // the rest of the step is skipped: x stays
            _direction = 0;
            return;
        }
        const double v1 = _v;
        _v = (2.0 - _w0) / (2.0 + _w0) * v1 + _dt / (2.0 + _w0) * (ue + _u);
        _x = _x + _dt / 2.0 * (_v + v1);
        _u = ue;
    }
    double velocity() const { return _v; }
    double position() const { return _x; }
    int direction() const { return _direction; }

  private:
    double _dt = 0.0, _w0 = 0.0, _us = 0.0, _uk = 0.0;
    double _u = 0.0, _x = 0.0, _v = 0.0;
    int _direction = 0; // 0 sticking, +1 / -1 sliding with positive / negative velocity
};

} // namespace koppla::tlm
