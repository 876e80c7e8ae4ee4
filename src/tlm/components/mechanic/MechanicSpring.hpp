#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A translational TLM spring with a free length and drift correction, C-type (Hopsan's generated
// MechanicSpring) (docs/components/MechanicSpring.md).
class MechanicSpring final : public ComponentOf<MechanicSpring, Kind::C> {
  public:
    static constexpr std::string_view kTypeName = "MechanicSpring";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    SignalIn _Ks, _x0, _eps, _alpha;
    double _c1 = 0.0, _c2 = 0.0;   // the waves written last step
    double _c1f = 0.0, _c2f = 0.0; // the filtered waves
};

} // namespace koppla::tlm
