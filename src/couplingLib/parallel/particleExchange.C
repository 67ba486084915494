#include "particleExchange.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "scalarList.H"

#include <algorithm>
#include <numeric>

namespace
{

// Doubles per bead: id, x (3), v (3), f (3), w (3), d, m, frozen
constexpr int beadWidth = 16;

void pack(const magDEM::Particles& p, Foam::List<Foam::scalar>& buffer)
{
    buffer.setSize(beadWidth*p.size());
    Foam::label k = 0;
    for (magDEM::Index i = 0; i < p.size(); ++i)
    {
        buffer[k++] = double(p.id[i]);
        for (const std::vector<magDEM::Vec3>* v : {&p.position, &p.velocity, &p.force, &p.angularVelocity})
        {
            for (int a = 0; a < 3; ++a) buffer[k++] = (*v)[i][a];
        }
        buffer[k++] = p.diameter[i];
        buffer[k++] = p.mass[i];
        buffer[k++] = p.frozen[i];
    }
}

void unpackOnto(const Foam::List<Foam::scalar>& buffer, magDEM::Particles& p)
{
    for (Foam::label k = 0; k < buffer.size(); k += beadWidth)
    {
        const Foam::scalar* b = &buffer[k];
        p.id.push_back(magDEM::ParticleId(b[0]));
        p.position.emplace_back(b[1], b[2], b[3]);
        p.velocity.emplace_back(b[4], b[5], b[6]);
        p.force.emplace_back(b[7], b[8], b[9]);
        p.angularVelocity.emplace_back(b[10], b[11], b[12]);
        p.torque.push_back(magDEM::Vec3::Zero());
        p.diameter.push_back(b[13]);
        p.mass.push_back(b[14]);
        p.frozen.push_back((unsigned char)(b[15]));
    }
}

} // End anonymous namespace


magDEM::Particles Foam::firstParticles(const magDEM::Particles& particles, magDEM::Index n)
{
    std::vector<magDEM::Index> first(n);
    std::iota(first.begin(), first.end(), 0);
    magDEM::Particles copy = particles;
    copy.permute(first);
    return copy;
}


magDEM::Particles Foam::allGatherParticles(const magDEM::Particles& mine)
{
    List<List<scalar>> buffers(Pstream::nProcs());
    pack(mine, buffers[Pstream::myProcNo()]);
    Pstream::gatherList(buffers);
    Pstream::scatterList(buffers);

    magDEM::Particles all;
    for (const List<scalar>& buffer : buffers)
    {
        unpackOnto(buffer, all);
    }
    // by id, the first processor's copy kept (stable sort, then unique)
    std::vector<magDEM::Index> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](magDEM::Index a, magDEM::Index b)
    {
        return all.id[a] < all.id[b];
    });
    order.erase
    (
        std::unique(order.begin(), order.end(), [&](magDEM::Index a, magDEM::Index b)
        {
            return all.id[a] == all.id[b];
        }),
        order.end()
    );
    all.permute(order);
    all.nextId = returnReduce(mine.nextId, maxOp<magDEM::ParticleId>());
    return all;
}
