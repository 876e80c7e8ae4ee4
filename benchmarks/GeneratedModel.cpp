#include "GeneratedModel.hpp"

#include <fmt/format.h>

namespace koppla::bench {

std::string generatedLineModel(int segments, double stop, double timestep) {
    std::string objects, connections;
    auto component = [&](std::string_view type, const std::string& name, std::string params) {
        objects += fmt::format("      <component typename=\"{}\" name=\"{}\">\n        <parameters>{}</parameters>\n      </component>\n",
                               type, name, params);
    };
    auto param = [](std::string_view name, std::string_view value) {
        return fmt::format("<parameter name=\"{}\" value=\"{}\" type=\"double\"/>", name, value);
    };
    auto connect = [&](const std::string& a, std::string_view pa, const std::string& b, std::string_view pb) {
        connections += fmt::format("      <connect startcomponent=\"{}\" startport=\"{}\" endcomponent=\"{}\" endport=\"{}\"/>\n",
                                   a, pa, b, pb);
    };
    component("SignalStep", "Step", param("y_0#Value", "1e5") + param("y_A#Value", "100e5") + param("t_step#Value", "0.01"));
    component("HydraulicPressureSourceC", "Source", "");
    connect("Step", "out", "Source", "p");
    std::string upstream = "Source";
    std::string upstreamPort = "P1";
    for (int i = 0; i < segments; ++i) {
        const std::string o = fmt::format("Orifice_{}", i), v = fmt::format("Volume_{}", i);
        const std::string s = fmt::format("Sensor_{}", i), g = fmt::format("Gain_{}", i);
        component("HydraulicLaminarOrifice", o, param("Kc#Value", "1e-10"));
        component("HydraulicVolumeMultiPort", v, param("V#Value", "1e-4") + param("Beta_e#Value", "1e9") + param("alpha#Value", "0.1"));
        component("HydraulicPressureSensor", s, "");
        component("SignalGain", g, param("k#Value", "1e-5"));
        connect(upstream, upstreamPort, o, "P1");
        connect(o, "P2", v, "P1");
        connect(s, "P1", o, "P2");
        connect(s, "out", g, "in");
        upstream = v;
        upstreamPort = "P1";
    }
    component("HydraulicLaminarOrifice", "Outlet", param("Kc#Value", "1e-10"));
    component("HydraulicTankC", "Tank", "");
    connect(upstream, upstreamPort, "Outlet", "P1");
    connect("Outlet", "P2", "Tank", "P1");
    return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<hopsanmodelfile hmfversion="0.4" hopsancoreversion="2.20.0">
  <system typename="Subsystem" name="GeneratedLine">
    <simulationtime start="0" stop="{}" timestep="{}" inherit_timestep="true"/>
    <simulationlogsettings numsamples="2048" starttime="0"/>
    <parameters/>
    <objects>
{}    </objects>
    <connections>
{}    </connections>
  </system>
</hopsanmodelfile>
)",
                       stop, timestep, objects, connections);
}

} // namespace koppla::bench
