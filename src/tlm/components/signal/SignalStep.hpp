#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Step: y_0 before t_step, y_0 + y_A from t_step on.
class SignalStep final : public ComponentOf<SignalStep, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalStep";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalOut _out;
    SignalIn _y0, _yA, _tStep;
};

} // namespace koppla::tlm
