#pragma once
#include "tlm/Component.hpp"
#include "tlm/HotMemory.hpp"

#include <cstddef>

namespace koppla::tlm {

// A delay that follows its input dT: out(t) = in(t - dT), the buffer kept as Hopsan keeps it when
// dT changes (docs/components/SignalVariableTimeDelay.md).
class SignalVariableTimeDelay final : public ComponentOf<SignalVariableTimeDelay, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalVariableTimeDelay";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void resize(std::size_t samples, double time);
    void reserve(std::size_t capacity);
    double& at(std::size_t i) { // i = 0: the oldest value
        const std::size_t k = _head + i;
        return _buffer[k < _buffer.size() ? k : k - _buffer.size()];
    }

    SignalIn _dT, _in;
    SignalOut _out;
    double _maxMem = 50.0;
    // A queue of _size values (oldest first) in a ring of _buffer.size() >= _size slots.
    HotVector<double> _buffer{0.0};
    std::size_t _head = 0, _size = 0;
};

} // namespace koppla::tlm
