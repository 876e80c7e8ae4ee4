#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

#include <vector>

namespace koppla::tlm {

// A hose (line) with frequency-dependent friction: a TLM line of the wave travel time l/a with
// distributed laminar/turbulent resistance and wall damping (Hopsan's HydraulicHose, after the
// old Hopsan line model; docs/components/HydraulicHose.md).
class HydraulicHose final : public ComponentOf<HydraulicHose, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicHose";
    void initialize() override;
    void step(double time) override;

    // Pressure drop of a steady flow q in a pipe (diameter d, length l): Hagen-Poiseuille below
    // Re = 2300, Blasius above. Returns R*q; `R` gets the linearised resistance.
    static double frictionDrop(double q, double d, double l, double rho, double eta, double& R);

protected:
    void configure(Configurator& c) override;

private:
    // State of one line end.
    struct End {
        HydraulicNode node;
        HotVector<double> sent;            // waves sent into the line, one per step
        FirstOrderTransferFunction friction; // (1 + s/W2)/(1 + s/W1) on the arriving wave
        FirstOrderTransferFunction wall;     // (1 + s/W4)/(1 + s/W3) after it
        double R = 0.0;                      // linearised resistance (averaged over two steps)
        double Rprev = 0.0;
        double laminarState = 0.0;   // the discrete filter of the laminar friction term
        double turbulentState = 0.0; // ... and of its turbulent excess
    };
    End _e1, _e2;
    SignalIn _rho, _eta, _d, _l;
    double _betaE = 1e9;
    double _etaW = 0.03;

    // Set up in initialize().
    double _Zc0 = 0.0;           // impedance of the line without friction
    double _Rw = 0.0;            // wall resistance
    double _TN = 0.0;            // delay used in the filters, NT dt
    double _BC = 0.0;            // 1/(2 kappa NT + 1)
    double _AC = 0.0;            // -(2 kappa NT - 1)/(2 kappa NT + 1)
    std::size_t _delaySteps = 1; // int(NT): steps from sending a wave to its arrival
    std::size_t _write = 0;      // ring-buffer slot written this step
};

} // namespace koppla::tlm
