#pragma once
#include "tlm/Component.hpp"
#include "tlm/HotMemory.hpp"

#include <string>
#include <vector>

namespace koppla::tlm {

// Writes the signals on the multiport "in" to a file of its own (CSV column- or row-wise,
// Hopsan's row-wise CSV or PLO), every dt seconds (docs/components/SignalLogger.md).
class SignalLogger final : public ComponentOf<SignalLogger, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalLogger";
    void initialize() override;
    void step(double time) override;
    void finalize() override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalMultiIn _in;
    SignalIn _dt;
    std::string _path, _names, _aliases, _units;
    int _filetype = 0;
    std::vector<std::string> _nameList, _aliasList, _unitList;
    double _lastLogTime = 0.0;
    HotVector<double> _samples{}; // rows of time and the inputs, written in finalize()
};

} // namespace koppla::tlm
