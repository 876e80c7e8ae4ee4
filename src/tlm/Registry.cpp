#include "tlm/Registry.hpp"

namespace koppla::tlm {

const ComponentEntry* Registry::find(std::string_view typeName) const {
    for (const auto& e : _entries)
        if (e.typeName == typeName) return &e;
    return nullptr;
}

std::unique_ptr<Component> Registry::create(std::string_view typeName, std::string_view name) const {
    const ComponentEntry* entry = find(typeName);
    KOPPLA_CHECK(entry != nullptr, "component '{}': unknown component type '{}'", name, typeName);
    auto c = entry->create();
    c->setName(std::string(name));
    return c;
}

} // namespace koppla::tlm
