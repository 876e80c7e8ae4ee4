#include "DeckTestSupport.hpp"

namespace koppla::dyna::test {

namespace {

std::string num(double x) {
    return fmt::format("{:.17g}", x);
}

std::string vec(const fe::Vec3& v) {
    return fmt::format("({} {} {})", num(v[0]), num(v[1]), num(v[2]));
}

template <typename T>
std::string list(const std::vector<T>& values) {
    std::string out;
    for (const auto& v : values) out += fmt::format(" {}", v);
    return out;
}

} // namespace

std::string describe(const fe::Model& m) {
    std::string s = fmt::format("title '{}'\n", m.title);
    for (const auto& n : m.nodes)
        s += fmt::format("node {} {} tc {} rc {}\n", n.id, vec(n.x), n.tc, n.rc);
    for (const auto& e : m.solids)
        s += fmt::format("solid {} part {} nodes{}\n", e.id, e.part,
                         list(std::vector<int>(e.nodes.begin(), e.nodes.end())));
    for (const auto& p : m.parts)
        s += fmt::format("part {} '{}' sec {} mat {} hg {}\n", p.id, p.title, p.section, p.material,
                         p.hourglass);
    for (const auto& x : m.sections) s += fmt::format("section {} elform {}\n", x.id, x.elform);
    for (const auto& x : m.materials)
        s += fmt::format("material {} kind {} rho {} E {} nu {} cmo {} con {} {}\n", x.id,
                         static_cast<int>(x.kind), num(x.rho), num(x.E), num(x.nu), x.cmo, x.con1,
                         x.con2);
    for (const auto& x : m.hourglasses)
        s += fmt::format("hourglass {} ihq {} qm {}\n", x.id, x.ihq, num(x.qm));
    for (const auto& x : m.nodeSets)
        s += fmt::format("nodeset {} '{}'{}\n", x.id, x.title, list(x.nodes));
    for (const auto& x : m.segmentSets) {
        s += fmt::format("segset {} '{}'", x.id, x.title);
        for (const auto& seg : x.segments)
            s += fmt::format(" [{} {} {} {}]", seg[0], seg[1], seg[2], seg[3]);
        s += "\n";
    }
    for (const auto& x : m.partSets) s += fmt::format("partset {}{}\n", x.id, list(x.parts));
    for (const auto& x : m.curves) {
        s += fmt::format("curve {} sfa {} sfo {} offa {} offo {}", x.id, num(x.sfa), num(x.sfo),
                         num(x.offa), num(x.offo));
        for (std::size_t i = 0; i < x.abscissa.size(); ++i)
            s += fmt::format(" ({} {})", num(x.abscissa[i]), num(x.ordinate[i]));
        s += "\n";
    }
    for (const auto& x : m.spcs)
        s += fmt::format("spc set {} node {} dof {}{}{}{}{}{}\n", x.nodeSet, x.node, x.dof[0],
                         x.dof[1], x.dof[2], x.dof[3], x.dof[4], x.dof[5]);
    for (const auto& x : m.motions)
        s += fmt::format("motion target {} id {} dof {} vad {} curve {} sf {} birth {} death {}\n",
                         static_cast<int>(x.target), x.id, x.dof, x.vad, x.curve, num(x.sf),
                         num(x.birth), num(x.death));
    for (const auto& x : m.initialVelocities)
        s += fmt::format("iv set {} node {} partset {} part {} all {} v {} omega {} centre {} "
                         "exempt {} {}\n",
                         x.nodeSet, x.node, x.partSet, x.part, x.allNodes, vec(x.v), vec(x.omega),
                         vec(x.centre), x.exemptNodeSet, vec(x.exemptV));
    for (const auto& x : m.segmentLoads)
        s += fmt::format("load segset {} curve {} sf {} at {}\n", x.segmentSet, x.curve, num(x.sf),
                         num(x.arrival));
    for (const auto& x : m.contacts)
        s +=
            fmt::format("contact {} kind {} a {}:{} b {}:{} fs {} fd {} vdc {} sfs {} {} soft {}\n",
                        x.id, static_cast<int>(x.kind), static_cast<int>(x.a.type), x.a.id,
                        static_cast<int>(x.b.type), x.b.id, num(x.fs), num(x.fd), num(x.vdc),
                        num(x.sfsa), num(x.sfsb), x.soft);
    for (const auto& x : m.stiffnessDamping)
        s += fmt::format("stiffdamp part {} set {} coef {}\n", x.part, x.partSet, num(x.coef));
    for (const auto& x : m.frequencyDamping)
        s += fmt::format("freqdamp {} {} {} set {}\n", num(x.cdamp), num(x.flow), num(x.fhigh),
                         x.partSet);
    const auto& c = m.control;
    s += fmt::format("control end {} cycles {} tssfac {} dtinit {} slsfac {} ihq {} qh {}\n",
                     num(c.endTime), c.endCycles, num(c.tssfac), num(c.dtInit), num(c.slsfac),
                     c.ihq, num(c.qh));
    const auto& d = m.database;
    s += fmt::format("database nodout {} elout {} glstat {} d3plot {} nodes{} solids{}\n",
                     num(d.nodoutDt), num(d.eloutDt), num(d.glstatDt), num(d.d3plotDt),
                     list(d.historyNodes), list(d.historySolids));
    return s;
}

::testing::AssertionResult contains(const std::string& message,
                                    std::initializer_list<std::string> parts) {
    for (const auto& part : parts)
        if (message.find(part) == std::string::npos)
            return ::testing::AssertionFailure()
                   << "'" << message << "' does not contain '" << part << "'";
    return ::testing::AssertionSuccess();
}

} // namespace koppla::dyna::test
