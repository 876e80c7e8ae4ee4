#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/signal/LookupTableData.hpp"

#include <string>

namespace koppla::tlm {

// 2D table lookup: out = the multilinear interpolation of (row and col) in a grid table read from
// a CSV file or text, the inputs limited to the grid (docs/components/Signal2DLookupTable.md).
class Signal2DLookupTable final : public ComponentOf<Signal2DLookupTable, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "Signal2DLookupTable";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _row, _col;
    SignalOut _out;
    std::string _filename, _text, _comment;
    int _numlineskip = 0;
    bool _reload = true;
    GridTable _table;
};

} // namespace koppla::tlm
