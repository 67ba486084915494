// magDEM: the registry of pair laws acting across a gap — one row per law.
//
// Adding a law: its header (PairLaw.hpp says what it defines), one row in
// PairLawTypes below, its test and its page under doc/models/
// (doc/ARCHITECTURE.md, "Add a pair law"). The settings (SceneSettings::pairLaw<L>()),
// the forceModels names, the <name>Props reader and echo, the force audit,
// the force breakdown of the instability diagnosis and the pair loop's
// stages all follow from the row.
#pragma once

#include "magDEM/forces/Dipole.hpp"
#include "magDEM/forces/DoubleLayer.hpp"
#include "magDEM/forces/VanDerWaals.hpp"

#include <array>
#include <cstddef>
#include <tuple>

namespace magDEM {

template <class... Laws>
struct LawList {
    static constexpr std::size_t size = sizeof...(Laws);
};

// The table. The order is the order of evaluation (central laws first, as
// the pair loop sums them) and of the audit's rows.
using PairLawTypes = LawList<VanDerWaals, DoubleLayer, Dipole>;

inline constexpr std::size_t pairLawCount = PairLawTypes::size;

// A law of the scene: whether it is on, and its parameters.
template <class Law_>
struct LawSetting {
    using Law = Law_;
    bool on = true;
    typename Law_::Params params;
};

namespace detail {
template <class List>
struct SettingsOf;
template <class... Laws>
struct SettingsOf<LawList<Laws...>> {
    using type = std::tuple<LawSetting<Laws>...>;
};
template <class List>
struct InstancesOf;
template <class... Laws>
struct InstancesOf<LawList<Laws...>> {
    using type = std::tuple<Laws...>;
};
template <class F, class... Laws>
void forEach(LawList<Laws...>, F&& f)
{
    (f(static_cast<Laws*>(nullptr)), ...);
}
} // namespace detail

using PairLawSettings = detail::SettingsOf<PairLawTypes>::type;
// One instance of every law of the table (a scene's laws).
using PairLawInstances = detail::InstancesOf<PairLawTypes>::type;

// f(static_cast<Law*>(nullptr)) for every law of the table, in its order.
template <class F>
void forEachPairLaw(F&& f)
{
    detail::forEach(PairLawTypes{}, std::forward<F>(f));
}

// f(setting) for every LawSetting<Law> of `settings`, in the table's order
// (the law's type: typename std::decay_t<decltype(setting)>::Law).
template <class Settings, class F>
void forEachLawSetting(Settings& settings, F&& f)
{
    std::apply([&](auto&... setting) { (f(setting), ...); }, settings);
}

// Which laws of `settings` are on, in the table's order.
inline std::array<bool, pairLawCount> pairLawsOn(const PairLawSettings& settings)
{
    return std::apply([](const auto&... setting) { return std::array<bool, pairLawCount>{setting.on...}; },
                      settings);
}

// The names of the table's laws, in its order.
inline std::array<const char*, pairLawCount> pairLawNames()
{
    std::array<const char*, pairLawCount> names{};
    std::size_t k = 0;
    forEachPairLaw([&](auto* law) { names[k++] = std::remove_pointer_t<decltype(law)>::name; });
    return names;
}

} // namespace magDEM
