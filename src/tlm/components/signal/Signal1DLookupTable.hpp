#pragma once
#include "tlm/Component.hpp"
#include "tlm/HotMemory.hpp"

#include <string>

namespace koppla::tlm {

// Table lookup: out = the linear interpolation of in in two columns of a CSV file or text, held at
// the end values outside the table (docs/components/Signal1DLookupTable.md).
class Signal1DLookupTable final : public ComponentOf<Signal1DLookupTable, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "Signal1DLookupTable";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void load();

    SignalIn _in;
    SignalOut _out;
    std::string _filename, _text, _csvsep = ",", _comment;
    int _inid = 0, _outid = 1, _numlineskip = 0;
    bool _reload = true;
    HotVector<double> _x, _y; // strictly increasing index, values
};

} // namespace koppla::tlm
