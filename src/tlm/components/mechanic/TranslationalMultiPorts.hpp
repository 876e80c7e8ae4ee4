#pragma once
// Shared by the translational masses with multiports (MechanicMultiPortTranslationalMass,
// MechanicTranslationalMassWithCoulombFrictionAndMultiPorts): every connection of P1 moves with
// v1 = -v2, every connection of P2 with v2; each keeps its start offset. The force on each
// connection follows its own TLM boundary, and the mass sees the sums of c and Zc of each side.

#include "tlm/Component.hpp"

#include <vector>

namespace koppla::tlm {

class TranslationalMultiPorts {
  public:
    // Records the start positions; returns an error text ("" if fine) when the start velocities
    // within a multiport or between P1 and P2 (v1 = -v2) do not match (Hopsan stops there).
    std::string start(const MechanicMultiNode& p1, const MechanicMultiNode& p2) {
        if (p1.empty() || p2.empty()) return "ports P1 and P2 must both be connected";
        _startX1.clear();
        _startX2.clear();
        for (const auto& n : p1) _startX1.push_back(n.x());
        for (const auto& n : p2) _startX2.push_back(n.x());
        const double v1 = p1.front().v(), v2 = p2.front().v();
        for (const auto& n : p1)
            if (n.v() != v1) return "start velocities in multiport P1 do not match";
        for (const auto& n : p2)
            if (n.v() != v2) return "start velocities in multiport P2 do not match";
        if (v1 != -v2) return "start velocities of P1 and P2 do not match (expected v1 = -v2)";
        return {};
    }
    double startX2() const { return _startX2.front(); }

    static void sum(const MechanicMultiNode& p, double& c, double& Zc) {
        c = 0.0;
        Zc = 0.0;
        for (const auto& n : p) {
            c += n.c();
            Zc += n.Zc();
        }
    }

    // x2 is the position of P2's first connection.
    void write(const MechanicMultiNode& p1, const MechanicMultiNode& p2, double x2, double v2,
               double m) const {
        const double v1 = -v2, x20 = _startX2.front();
        for (std::size_t i = 0; i < p1.size(); ++i) {
            const auto& n = p1[i];
            n.f() = n.c() + n.Zc() * v1;
            n.x() = _startX1[i] + x20 - x2;
            n.v() = v1;
            n.me() = m;
        }
        for (std::size_t i = 0; i < p2.size(); ++i) {
            const auto& n = p2[i];
            n.f() = n.c() + n.Zc() * v2;
            n.x() = _startX2[i] - x20 + x2;
            n.v() = v2;
            n.me() = m;
        }
    }

  private:
    std::vector<double> _startX1, _startX2;
};

} // namespace koppla::tlm
