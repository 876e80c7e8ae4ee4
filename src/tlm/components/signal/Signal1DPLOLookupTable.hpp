#pragma once
#include "tlm/Component.hpp"
#include "tlm/HotMemory.hpp"

#include <string>

namespace koppla::tlm {

// Table lookup in two named columns of a Hopsan PLO file: out = the linear interpolation of in,
// the end values outside (docs/components/Signal1DPLOLookupTable.md).
class Signal1DPLOLookupTable final : public ComponentOf<Signal1DPLOLookupTable, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "Signal1DPLOLookupTable";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void load();

    SignalIn _in;
    SignalOut _out;
    std::string _filename, _text, _invar = "Time", _outvar = "Data";
    bool _reload = true;
    HotVector<double> _x, _y; // strictly increasing index, values
};

} // namespace koppla::tlm
