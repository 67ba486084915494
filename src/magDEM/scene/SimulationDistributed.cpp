// magDEM: a Simulation distributed over slabs (Simulation.hpp;
// doc/theory/parallel.md): migration of beads with their whole state, the
// ghosts within one list radius of the slab's faces, and the per-step
// exchange of their motion.
#include "magDEM/scene/Simulation.hpp"
#include "magDEM/scene/SimulationHalo.hpp"

#include "magDEM/forces/Dipole.hpp"
#include "magDEM/scene/StabilityMonitor.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace magDEM {

namespace {
constexpr int left = 0, right = 1;

// Per-particle values flattened to doubles for the messages.
void put(std::vector<double>& b, double v) { b.push_back(v); }
void put(std::vector<double>& b, const Vec3& v) { b.insert(b.end(), {v.x(), v.y(), v.z()}); }
void put(std::vector<double>& b, unsigned char v) { b.push_back(v); }
void put(std::vector<double>& b, ParticleId v)
{
    double bits;
    static_assert(sizeof bits == sizeof v);
    std::memcpy(&bits, &v, sizeof v);
    b.push_back(bits);
}
void get(const double*& b, double& v) { v = *b++; }
void get(const double*& b, Vec3& v) { v = Vec3(b[0], b[1], b[2]); b += 3; }
void get(const double*& b, unsigned char& v) { v = static_cast<unsigned char>(*b++); }
void get(const double*& b, ParticleId& v) { std::memcpy(&v, b++, sizeof v); }

template <class T> T zeroOf()
{
    if constexpr (std::is_same_v<T, Vec3>) return Vec3::Zero();
    else return T{};
}
} // namespace

template <class Visit>
void Simulation::forEachParticleArray(IntegratorHistory& history, Visit&& visit)
{
    Particles& p = particles_;
    visit(p.id);
    visit(p.position);
    visit(p.velocity);
    visit(p.force);
    visit(p.angularVelocity);
    visit(p.torque);
    visit(p.diameter);
    visit(p.mass);
    visit(p.frozen);
    visit(externalForce_);
    visit(moment_);
    if (inducedDipoles()) visit(momentVector_);
    visit(walls_.springs());
    visit(drag_.liquidVelocity);
    // by the model, not by the arrays: a processor may start without beads
    if (settings_.models.drag) visit(drag_.coefficient);
    if (settings_.models.drag && settings_.rotation) visit(drag_.rotationalCoefficient);
    for (auto& array : history.arrays) visit(array);
}

std::array<std::vector<double>, 2>
Simulation::exchangeWithNeighbours(const std::array<std::vector<double>, 2>& toSide) const
{
    // The first exchange sends left and receives from the right, the second
    // the other way, so that with two processors (both neighbours the same)
    // the messages still pair up.
    const auto& sides = halo_->side;
    std::array<std::vector<double>, 2> fromSide;
    fromSide[right] = communicator_->sendReceive(sides[left].rank, toSide[left], sides[right].rank);
    fromSide[left] = communicator_->sendReceive(sides[right].rank, toSide[right], sides[left].rank);
    return fromSide;
}

void Simulation::startDistribution(bool continuing)
{
    const int rank = communicator_->rank(), processors = communicator_->size();
    if (slabs_.processors() != processors)
        throw std::invalid_argument("magDEM: the domain decomposition has " + std::to_string(slabs_.processors())
                                    + " slabs for " + std::to_string(processors) + " processors");
    slabs_.check(settings_.domain, neighbours_->listRadius());
    halo_ = std::make_unique<Halo>();
    const bool periodic = settings_.domain.periodicX;
    auto& sides = halo_->side;
    sides[left].rank = rank > 0 ? rank - 1 : (periodic ? processors - 1 : -1);
    sides[right].rank = rank + 1 < processors ? rank + 1 : (periodic ? 0 : -1);
    // A continued run may hold beads that entered a neighbour's slab since
    // the last list build (they migrate at the next one).
    Index strangers = 0;
    for (Index i = 0; i < particles_.size(); ++i) {
        const int owner = slabs_.ownerOf(settings_.domain.wrap(particles_.position[i]).x());
        strangers += owner != rank && !(continuing && (owner == sides[left].rank || owner == sides[right].rank));
    }
    const std::int64_t misplaced = communicator_->sum(static_cast<std::int64_t>(strangers));
    if (misplaced > 0)
        throw std::invalid_argument("magDEM: " + std::to_string(misplaced)
                                    + " beads were given to a processor whose slab does not hold"
                                      " their centre; give each processor ownedBy(all, slabs, rank)"
                                      " (or, to continue, the beads of its own state)");
    halo_->width = neighbours_->listRadius();
    const double length = settings_.domain.length().x();
    sides[left].shift = rank > 0 ? 0.0 : length;    // the first slab's left is the box's right end
    sides[right].shift = rank + 1 < processors ? 0.0 : -length;
}

void Simulation::dropGhosts()
{
    IntegratorHistory history = integrator_ ? integrator_->history() : IntegratorHistory{};
    forEachParticleArray(history, [&](auto& array) { array.resize(std::min<std::size_t>(array.size(), owned_)); });
    if (integrator_) integrator_->setHistory(history);
    for (auto& s : halo_->side) s.ghosts = 0;
}

void Simulation::migrate()
{
    // Between builds a bead moves less than half the skin (plus a stride),
    // far less than a slab (>= two list radii): it can only enter a neighbour's.
    const int rank = communicator_->rank();
    std::vector<Index> stay;
    std::array<std::vector<Index>, 2> leave;
    for (Index i = 0; i < owned_; ++i) {
        particles_.position[i] = settings_.domain.wrap(particles_.position[i]);
        const int owner = slabs_.ownerOf(particles_.position[i].x());
        if (owner == rank) stay.push_back(i);
        else if (owner == halo_->side[left].rank) leave[left].push_back(i);
        else if (owner == halo_->side[right].rank) leave[right].push_back(i);
        else
            throw std::logic_error("magDEM: particle id " + std::to_string(particles_.id[i])
                                   + " crossed more than one slab between two list builds");
    }

    migrations_ += static_cast<long>(leave[left].size() + leave[right].size());
    IntegratorHistory history = integrator_ ? integrator_->history() : IntegratorHistory{};
    // A message: the bead count, the records, then the leaving beads' springs
    // (the list's springs are collected only when a bead leaves: most builds
    // move none across a face).
    const bool leaving = !leave[left].empty() || !leave[right].empty();
    const std::vector<PairSpring> springs = leaving ? neighbours_->springs() : std::vector<PairSpring>{};
    std::array<std::vector<double>, 2> message;
    for (int s : {left, right}) {
        std::vector<double>& b = message[s];
        b.push_back(static_cast<double>(leave[s].size()));
        forEachParticleArray(history, [&](auto& array) {
            for (Index i : leave[s]) put(b, array[i]);
        });
        std::unordered_set<ParticleId> ids;
        for (Index i : leave[s]) ids.insert(particles_.id[i]);
        for (const PairSpring& spring : springs)
            if (ids.count(spring.first) || ids.count(spring.second)) {
                put(b, spring.first);
                put(b, spring.second);
                put(b, spring.value);
            }
    }
    if (leaving) forEachParticleArray(history, [&](auto& array) { permuteValues(array, stay); });

    const auto arrived = exchangeWithNeighbours(message);
    for (int s : {right, left}) {
        if (arrived[s].empty()) continue;
        const double* b = arrived[s].data();
        const auto count = static_cast<std::size_t>(*b++);
        forEachParticleArray(history, [&](auto& array) {
            using T = typename std::decay_t<decltype(array)>::value_type;
            for (std::size_t k = 0; k < count; ++k) {
                T value;
                get(b, value);
                array.push_back(value);
            }
        });
        for (const double* end = arrived[s].data() + arrived[s].size(); b < end;) {
            PairSpring spring;
            get(b, spring.first);
            get(b, spring.second);
            get(b, spring.value);
            arrivedSprings_.push_back(spring);
        }
    }
    if (integrator_) integrator_->setHistory(history);
    owned_ = particles_.size();
}

void Simulation::exchangeGhosts()
{
    // The owned beads within one list radius of a face go to that
    // neighbour: every pair within the list radius of an owned bead here
    // then has both beads here.
    const int rank = communicator_->rank();
    const double lo = slabs_.bounds[rank] + halo_->width, hi = slabs_.bounds[rank + 1] - halo_->width;
    auto& sides = halo_->side;
    for (auto& s : sides) s.sent.clear();
    for (Index i = 0; i < owned_; ++i) {
        const double x = particles_.position[i].x();
        if (x < lo && sides[left].rank >= 0) sides[left].sent.push_back(i);
        if (x >= hi && sides[right].rank >= 0) sides[right].sent.push_back(i);
    }
    const auto ghostMessage = [&](const Halo::Side& s) {
        std::vector<double> b;
        for (Index i : s.sent) {
            put(b, particles_.id[i]);
            put(b, Vec3(particles_.position[i] + Vec3(s.shift, 0.0, 0.0)));
            put(b, particles_.velocity[i]);
            put(b, particles_.angularVelocity[i]);
            put(b, particles_.diameter[i]);
            put(b, particles_.mass[i]);
            put(b, particles_.frozen[i]);
        }
        return b;
    };
    constexpr std::size_t record = 1 + 3 + 3 + 3 + 1 + 1 + 1;
    const auto arrived = exchangeWithNeighbours({ghostMessage(sides[left]), ghostMessage(sides[right])});

    IntegratorHistory history = integrator_ ? integrator_->history() : IntegratorHistory{};
    const double dipoleMagnetisation = settings_.dipoleMagnetisationFraction * magnetisation_;
    for (int s : {right, left}) {
        sides[s].firstGhost = particles_.size();
        sides[s].ghosts = static_cast<Index>(arrived[s].size() / record);
        const double* b = arrived[s].data();
        for (Index k = 0; k < sides[s].ghosts; ++k) {
            Particles& p = particles_;
            ParticleId id;
            Vec3 x, v, w;
            double d, m;
            unsigned char frozen;
            get(b, id), get(b, x), get(b, v), get(b, w), get(b, d), get(b, m), get(b, frozen);
            p.id.push_back(id), p.position.push_back(x), p.velocity.push_back(v);
            p.angularVelocity.push_back(w), p.diameter.push_back(d), p.mass.push_back(m);
            p.frozen.push_back(frozen);
            moment_.push_back(Dipole::moment(d, settings_.solidDensity, dipoleMagnetisation));
        }
    }
    // The other per-particle arrays: zero for the ghosts (their forces and
    // their integration are their owners').
    const std::size_t n = particles_.position.size();
    forEachParticleArray(history, [&](auto& array) {
        using T = typename std::decay_t<decltype(array)>::value_type;
        array.resize(n, zeroOf<T>());
    });
    if (integrator_) integrator_->setHistory(history);
}

template <class T>
void Simulation::copyToGhostsOf(std::vector<T>& values) const
{
    if (!distributed()) return;
    const auto& sides = halo_->side;
    const auto message = [&](const Halo::Side& s) {
        std::vector<double> b;
        for (Index i : s.sent) put(b, values[i]);
        return b;
    };
    const auto arrived = exchangeWithNeighbours({message(sides[left]), message(sides[right])});
    for (int s : {right, left}) {
        const double* b = arrived[s].data();
        for (Index k = 0; k < sides[s].ghosts; ++k) get(b, values[sides[s].firstGhost + k]);
    }
}

template <class T>
void Simulation::addGhostsToOwnersOf(std::vector<T>& values) const
{
    if (!distributed()) return;
    // Back the way the ghosts came (those from the left go left): a
    // neighbour's ghosts of this slab's beads are in the order of this
    // slab's sent list to it.
    const auto& sides = halo_->side;
    const auto message = [&](const Halo::Side& s) {
        std::vector<double> b;
        for (Index k = 0; k < s.ghosts; ++k) put(b, values[s.firstGhost + k]);
        return b;
    };
    const auto returned = exchangeWithNeighbours({message(sides[left]), message(sides[right])});
    for (int s : {left, right}) {
        const double* b = returned[s].data();
        if (returned[s].empty()) continue;
        for (Index i : sides[s].sent) {
            T value;
            get(b, value);
            values[i] += value;
        }
    }
}

void Simulation::copyToGhosts(std::vector<double>& values) const { copyToGhostsOf(values); }
void Simulation::copyToGhosts(std::vector<Vec3>& values) const { copyToGhostsOf(values); }
void Simulation::addGhostsToOwners(std::vector<double>& values) const { addGhostsToOwnersOf(values); }
void Simulation::addGhostsToOwners(std::vector<Vec3>& values) const { addGhostsToOwnersOf(values); }

void Simulation::updateGhosts()
{
    // One message per side: position (shifted through a periodic face),
    // velocity and, with rotation, spin of every ghost the neighbour holds.
    const bool spin = settings_.rotation;
    auto& sides = halo_->side;
    const auto message = [&](const Halo::Side& s) {
        std::vector<double> b;
        b.reserve(s.sent.size() * (spin ? 9 : 6));
        for (Index i : s.sent) {
            put(b, Vec3(particles_.position[i] + Vec3(s.shift, 0.0, 0.0)));
            put(b, particles_.velocity[i]);
            if (spin) put(b, particles_.angularVelocity[i]);
        }
        return b;
    };
    const auto arrived = exchangeWithNeighbours({message(sides[left]), message(sides[right])});
    for (int s : {right, left}) {
        const double* b = arrived[s].data();
        for (Index k = sides[s].firstGhost; k < sides[s].firstGhost + sides[s].ghosts; ++k) {
            get(b, particles_.position[k]);
            get(b, particles_.velocity[k]);
            if (spin) get(b, particles_.angularVelocity[k]);
        }
    }
}

void Simulation::checkStabilityEverywhere() const
{
    // A diagnosis found on one processor stops them all, each with it.
    std::string diagnosis;
    try {
        if (!integrator_->stridesLookStable(particles_, timeStep_)) stability::checkStrides(*this);
        stability::checkOverlaps(*this, maxOverlapRatio_);
    } catch (const InstabilityError& error) {
        diagnosis = error.what();
    }
    if (!communicator_->any(!diagnosis.empty())) return;
    // The first processor's diagnosis, by rank, to every processor.
    std::vector<double> text(diagnosis.begin(), diagnosis.end());
    const auto all = communicator_->gather(text);
    std::vector<double> first;
    for (const auto& t : all)
        if (!t.empty()) { first = t; break; }
    const int processors = communicator_->size();
    std::vector<double> received = first;
    for (int r = 1; r < processors; ++r) {
        // processor 0 passes it on to each
        const bool master = communicator_->rank() == 0;
        const auto got = communicator_->sendReceive(master ? r : -1, first,
                                                     communicator_->rank() == r ? 0 : -1);
        if (communicator_->rank() == r) received = got;
    }
    throw InstabilityError(std::string(received.begin(), received.end())
                           + " (processor " + std::to_string(communicator_->rank()) + " of "
                           + std::to_string(processors) + ")");
}

} // namespace magDEM
