#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Integrator out = integral of in, trapezoidal (Tustin); starts from the start value of out.
class SignalIntegrator2 final : public ComponentOf<SignalIntegrator2, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalIntegrator2";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in;
    SignalOut _out;
    Integrator _integrator;
};

} // namespace koppla::tlm
