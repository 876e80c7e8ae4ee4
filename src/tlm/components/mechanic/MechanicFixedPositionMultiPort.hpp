#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A fixed point with a multiport: every connection has v = 0 and f = c
// (docs/components/MechanicFixedPositionMultiPort.md).
class MechanicFixedPositionMultiPort final
    : public ComponentOf<MechanicFixedPositionMultiPort, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicFixedPositionMultiPort";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicMultiNode _pm1;
    double _me = 1.0;
};

} // namespace koppla::tlm
