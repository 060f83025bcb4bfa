#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/scenario/Scenario.h>

#include <cstdio>
#include <map>
#include <sstream>

namespace shellmuscle {

namespace {

std::string format(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", x);
    return buffer;
}

const char* getPartName(PectoralisMajorTransfer::Part part) {
    switch (part) {
        case PectoralisMajorTransfer::Part::Clavicular:
            return "clavicular";
        case PectoralisMajorTransfer::Part::Sternal:
            return "sternal";
        case PectoralisMajorTransfer::Part::Both:
            return "both";
    }
    return "?";
}

struct Describe {
    std::ostringstream& out;
    void operator()(const MuscleParalysis& p) const {
        out << "paralysis "
            << (p.muscle.empty() ? std::string(getMuscleRoleAbbreviation(p.role)) : p.muscle)
            << " s [" << format(p.s0) << ", " << format(p.s1) << "] t [" << format(p.t0) << ", "
            << format(p.t1) << "] scale " << format(p.activationScale);
    }
    void operator()(const TendonTear& t) const {
        out << "tear";
        for (MuscleRole r : t.roles)
            out << " " << getMuscleRoleAbbreviation(r);
    }
    void operator()(const ReverseArthroplasty& r) const {
        out << "reverse arthroplasty glenosphere_radius_m " << format(r.glenosphereRadius_m)
            << " centre_medial_m " << format(r.centreMedialOffset_m) << " centre_inferior_m "
            << format(r.centreInferiorOffset_m) << " humerus_medial_m "
            << format(r.humerusMedialOffset_m) << " humerus_inferior_m "
            << format(r.humerusInferiorOffset_m);
    }
    void operator()(const PectoralisMajorTransfer& t) const {
        out << "pectoralis major transfer " << getPartName(t.part) << " onto SSC";
    }
};

Scenario makeTear(const std::string& name, std::vector<MuscleRole> roles) {
    Scenario s(name);
    s.add(TendonTear{std::move(roles)});
    return s;
}

const std::map<std::string, std::vector<MuscleRole>>& getTears() {
    using R = MuscleRole;
    static const std::map<std::string, std::vector<MuscleRole>> tears = {
        {"tear_ssp", {R::Supraspinatus}},
        {"tear_ssp_isp", {R::Supraspinatus, R::Infraspinatus}},
        {"tear_ssp_ssc", {R::Supraspinatus, R::Subscapularis}},
        {"tear_ssc", {R::Subscapularis}},
        {"tear_massive", {R::Supraspinatus, R::Infraspinatus, R::Subscapularis}}};
    return tears;
}

}  // namespace

Scenario& Scenario::add(ScenarioModification modification) {
    m_modifications.push_back(std::move(modification));
    return *this;
}

Scenario Scenario::combinedWith(const Scenario& other) const {
    Scenario out(m_name + "+" + other.m_name);
    out.m_modifications = m_modifications;
    out.m_modifications.insert(out.m_modifications.end(), other.m_modifications.begin(),
                               other.m_modifications.end());
    return out;
}

std::string Scenario::describe() const {
    std::ostringstream out;
    if (m_modifications.empty())
        out << "healthy\n";
    for (const ScenarioModification& m : m_modifications) {
        std::visit(Describe{out}, m);
        out << "\n";
    }
    return out.str();
}

std::vector<std::string> Scenario::getPredefinedNames() {
    std::vector<std::string> names = {"healthy", "paralysis_isp", "paralysis_isp_lower",
                                      "paralysis_sa"};
    for (const auto& t : getTears())
        names.push_back(t.first);
    names.push_back("rsa");
    for (const auto& t : getTears())
        names.push_back("rsa_" + t.first);
    for (const char* n : {"transfer_pmc", "transfer_pms", "transfer_pm"})
        names.push_back(n);
    return names;
}

Scenario Scenario::makePredefined(const std::string& name) {
    if (name == "healthy")
        return Scenario("healthy");
    if (name == "paralysis_isp" || name == "paralysis_isp_lower" || name == "paralysis_sa") {
        MuscleParalysis p;
        p.role = name == "paralysis_sa" ? MuscleRole::SerratusAnterior : MuscleRole::Infraspinatus;
        if (name == "paralysis_isp_lower")
            p.t0 = 0.5;
        Scenario s(name);
        s.add(p);
        return s;
    }
    if (const auto it = getTears().find(name); it != getTears().end())
        return makeTear(name, it->second);
    if (name == "rsa" || name.rfind("rsa_", 0) == 0) {
        Scenario s(name);
        if (name != "rsa") {
            const auto it = getTears().find(name.substr(4));
            if (it == getTears().end())
                throw Error("scenario '" + name + "': no tear named '" + name.substr(4) + "'");
            s.add(TendonTear{it->second});
        }
        s.add(ReverseArthroplasty{});
        return s;
    }
    if (name == "transfer_pmc" || name == "transfer_pms" || name == "transfer_pm") {
        Scenario s(name);
        s.add(TendonTear{{MuscleRole::Subscapularis}});
        PectoralisMajorTransfer t;
        t.part = name == "transfer_pmc"   ? PectoralisMajorTransfer::Part::Clavicular
                 : name == "transfer_pms" ? PectoralisMajorTransfer::Part::Sternal
                                          : PectoralisMajorTransfer::Part::Both;
        s.add(t);
        return s;
    }
    std::string known;
    for (const std::string& n : getPredefinedNames())
        known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown scenario '" + name + "' (known: " + known + ")");
}

}  // namespace shellmuscle
