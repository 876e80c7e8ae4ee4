#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// First-order low-pass filter G(s) = 1 / (1 + s/omega), Tustin, output limited to
// [y_min, y_max]; starts from the start values of in and out.
class SignalLP1Filter final : public ComponentOf<SignalLP1Filter, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalLP1Filter";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in;
    SignalOut _out;
    double _omega = 0.0, _yMin = 0.0, _yMax = 0.0;
    FirstOrderTransferFunction _filter;
};

} // namespace koppla::tlm
