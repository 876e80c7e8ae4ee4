#pragma once
// The two chambers and end stops of Hopsan's C-type pistons, shared by HydraulicSymmetricCylinderC
// (the equations of HydraulicCylinderC, docs/components/HydraulicCylinderC.md) and
// HydraulicSpringLoadedPistonC (an older copy of them: every wave clamped at c >= 0 and no
// cavitation rule). Each chamber is a TLM junction (HydraulicVolumeMultiPort) of its external
// connections, a piston port and a leakage port, with a volume that follows the position.

#include "tlm/Component.hpp"

#include <algorithm>
#include <array>

namespace koppla::tlm {

struct PistonGeometry {
    double A1 = 0.0, A2 = 0.0, sl = 0.0, V1 = 0.0, V2 = 0.0, Bp = 0.0, betaE = 0.0, cLeak = 0.0;
};

class PistonChambers {
public:
    static constexpr double kAlpha = 0.1; // low-pass coefficient of the chamber waves
    static constexpr double kWfak = 0.1;  // stiffness factor of the volume minimum and end stops

    enum class Waves {
        CavitationRule, // HydraulicCylinderC: a chamber with an external p == 0 pushes with
                        // max(ci, 0) and no impedance
        ClampAtZero,    // HydraulicSpringLoadedPistonC: every new wave is max(0, c)
    };

    PistonChambers(HydraulicMultiNode& p1, HydraulicMultiNode& p2, Waves waves)
        : _ch1{&p1}, _ch2{&p2}, _waves(waves) {}

    // Start: every connection gets the port's start pressure and an equal share of its start
    // flow; volumes from the start position (V_min with me = 1). Returns c3, Zx3 of the start.
    std::array<double, 2> initialize(const std::array<double, kMaxNodeVariables>& s1,
                                     const std::array<double, kMaxNodeVariables>& s2, double x3,
                                     double v3, const PistonGeometry& g, double dt) {
        HydraulicMultiNode& n1 = *_ch1.ports;
        HydraulicMultiNode& n2 = *_ch2.ports;
        const double p1 = s1[hyd::p], p2 = s2[hyd::p];
        for (const auto& node : n1) {
            node.p() = p1;
            node.q() = s1[hyd::q] / double(n1.size());
        }
        for (const auto& node : n2) {
            node.p() = p2;
            node.q() = s2[hyd::q] / double(n2.size());
        }
        const double V1min = g.betaE * dt * dt * g.A1 * g.A1 / kWfak;
        const double V2min = g.betaE * dt * dt * g.A2 * g.A2 / kWfak;
        const double V1 = std::max(g.V1 - g.A1 * x3, V1min);
        const double V2 = std::max(g.V2 + g.A2 * (g.sl + x3), V2min);
        const double Zc1 = impedance(n1.size(), g.betaE, V1, dt);
        const double Zc2 = impedance(n2.size(), g.betaE, V2, dt);
        const double qLeak = g.cLeak * (p1 - p2);
        _ch1.ci = p1 + Zc1 * (v3 * g.A1);
        _ch1.cl = p1 - Zc1 * qLeak;
        _ch1.Zc = Zc1;
        _ch2.ci = p2 + Zc2 * (-v3 * g.A2);
        _ch2.cl = p2 + Zc2 * qLeak;
        _ch2.Zc = Zc2;
        _cxLim = 0.0;
        for (const auto& node : n1) {
            node.c() = p1 + Zc1 * node.q();
            node.Zc() = Zc1;
        }
        for (const auto& node : n2) {
            node.c() = p2 + Zc2 * node.q();
            node.Zc() = Zc2;
        }
        return {g.A1 * _ch1.ci - g.A2 * _ch2.ci, g.A1 * g.A1 * Zc1 + g.A2 * g.A2 * Zc2 + g.Bp};
    }

    // One step given the mechanical port's x3, v3 and me (> 0); returns c3, Zx3 and the leakage.
    struct Result {
        double c3, Zx3, qLeak;
    };
    Result step(double x3, double v3, double me, bool useEndStops, bool endStopMemory,
                const PistonGeometry& g, double dt) {
        // Laminar leakage between the leakage ports, with the previous step's impedances.
        const double qLeak = g.cLeak * (_ch1.cl - _ch2.cl) / (1.0 + g.cLeak * (_ch1.Zc + _ch2.Zc));
        const double qi1 = v3 * g.A1, qi2 = -v3 * g.A2;
        const double V1min = g.betaE * dt * dt * g.A1 * g.A1 / (kWfak * me);
        const double V2min = g.betaE * dt * dt * g.A2 * g.A2 / (kWfak * me);
        const double V1 = std::max(g.V1 - g.A1 * x3, V1min);
        const double V2 = std::max(g.V2 + g.A2 * (g.sl + x3), V2min);
        stepChamber(_ch1, V1, qi1, -qLeak, g.betaE, dt);
        stepChamber(_ch2, V2, qi2, qLeak, g.betaE, dt);

        double cxLim = 0.0, ZxLim = 0.0;
        if (useEndStops)
            endStop(x3, v3, me, g.sl, dt, endStopMemory, cxLim, ZxLim);
        else
            _cxLim = 0.0;

        double ci1 = _ch1.ci, ci2 = _ch2.ci, Zc1 = _ch1.Zc, Zc2 = _ch2.Zc;
        if (_waves == Waves::CavitationRule) {
            if (_ch1.cavitating) {
                ci1 = std::max(ci1, 0.0);
                Zc1 = 0.0;
            }
            if (_ch2.cavitating) {
                ci2 = std::max(ci2, 0.0);
                Zc2 = 0.0;
            }
        }
        return {g.A1 * ci1 - g.A2 * ci2 + cxLim,
                g.A1 * g.A1 * Zc1 + g.A2 * g.A2 * Zc2 + g.Bp + ZxLim, qLeak};
    }

private:
    struct Chamber {
        HydraulicMultiNode* ports = nullptr;
        double ci = 0.0; // piston port
        double cl = 0.0; // leakage port
        double Zc = 0.0; // of the previous step
        bool cavitating = false;
    };

    // Zc = (N + 2)/2 betaE/V dt/(1 - alpha): N external connections and the two internal ports.
    static double impedance(std::size_t n, double betaE, double V, double dt) {
        return double(n + 2) / 2.0 * betaE / V * dt / (1.0 - kAlpha);
    }

    // p_mean = (sum of c_k + 2 Zc q_k)/(N + 2),  c_k <- alpha c_k + (1 - alpha)(2 p_mean - c_k - 2
    // Zc q_k).
    void stepChamber(Chamber& ch, double V, double qi, double ql, double betaE, double dt) const {
        HydraulicMultiNode& ports = *ch.ports;
        const double Zc = impedance(ports.size(), betaE, V, dt);
        double sum = (ch.ci + Zc * 2.0 * qi) + (ch.cl + Zc * 2.0 * ql);
        bool cavitating = false;
        for (const auto& node : ports) {
            sum += node.c() + 2.0 * Zc * node.q();
            cavitating = cavitating || node.p() == 0.0; // a Q component clamped it last step
        }
        const double pMean = sum / double(ports.size() + 2);
        const bool clamp = _waves == Waves::ClampAtZero;
        auto filtered = [&](double c, double q) {
            const double cNew = kAlpha * c + (1.0 - kAlpha) * (pMean * 2.0 - c - 2.0 * Zc * q);
            return clamp ? std::max(0.0, cNew) : cNew;
        };
        ch.ci = filtered(ch.ci, qi);
        ch.cl = filtered(ch.cl, ql);
        for (const auto& node : ports) {
            node.c() = filtered(node.c(), node.q());
            node.Zc() = Zc;
        }
        ch.Zc = Zc;
        ch.cavitating = cavitating;
    }

    // Outside [-s_l, 0] a stiff spring-damper pushes the piston back: Z0 = wfak me/dt,
    // ZxLim = Z0/(1 - a), force wave low-pass filtered with a = 0.5 (see HydraulicCylinderC.md
    // for the filter memory that Hopsan keeps in an uninitialised variable).
    void endStop(double x3, double v3, double me, double sl, double dt, bool memory, double& cxLim,
                 double& ZxLim) {
        constexpr double a = 0.5;
        const bool outside = -x3 > sl || -x3 < 0.0;
        double cNew = 0.0;
        ZxLim = 0.0;
        if (outside) {
            const double Z0 = kWfak * me / dt;
            const double overshoot = -x3 > sl ? x3 + sl : x3;
            ZxLim = Z0 / (1.0 - a);
            cNew = Z0 * overshoot / dt + ZxLim * v3;
        }
        if (!outside || !memory) _cxLim = 0.0; // inside the stroke it forgets
        _cxLim = a * _cxLim + (1.0 - a) * cNew;
        cxLim = _cxLim;
    }

    Chamber _ch1, _ch2;
    Waves _waves;
    double _cxLim = 0.0; // filtered end-stop force wave, kept between steps
};

} // namespace koppla::tlm
