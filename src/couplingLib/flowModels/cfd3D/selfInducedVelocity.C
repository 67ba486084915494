#include "selfInducedVelocity.H"
#include "Pstream.H"
#include "mathematicalConstants.H"
#include "tensor.H"
#include "labelVector.H"

#include <algorithm>
#include <cmath>
#include <complex>

namespace
{

// the cell offset along a periodic axis of n cells taken to its nearest image
Foam::label nearestImage(Foam::label r, Foam::label n)
{
    if (2*r > n) return r - n;
    if (2*r < -n) return r + n;
    return r;
}

} // End anonymous namespace


Foam::scalar Foam::cfd3DCoupling::loneBeadDragCoefficient(scalar viscosity, scalar diameter)
{
    return 3*constant::mathematical::pi*viscosity*diameter;
}


Foam::cfd3DCoupling::selfInducedVelocity::selfInducedVelocity
(
    const magDEM::VoxelGrid& grid, scalar nu
)
:
    grid_(grid),
    green_(width_*width_*width_, Zero),
    uncorrected_(0)
{
    sumLattice(nu);
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(green_, plusEqOp<symmTensor>());
        Pstream::listCombineScatter(green_);
    }
    forAll(green_, k)
    {
        green_[k] /= scalar(grid_.size());
    }
}


void Foam::cfd3DCoupling::selfInducedVelocity::sumLattice(scalar nu)
{
    // (D26): on the periodic lattice, per wavenumber k != 0, with
    // s_a = sin(k_a/2), c_a = cos(k_a/2), sigma_a = 2 s_a/h_a:
    //   the face flux of the interpolated H/A, the compact pressure
    //   gradient and the reconstruction (D9)-(D11) give U = P H/A,
    //   P = diag(c^2) - (c sigma)(c sigma)^T/|sigma|^2;
    //   H = (A - L) U + f, A = nu sum 2/h_a^2, L = nu |sigma|^2;
    //   so G(k) = (A I - (A - L) P)^-1 P.
    const scalar twoPi = constant::mathematical::twoPi;
    const std::array<magDEM::Index, 3>& n = grid_.count;
    const vector h(grid_.edge.x(), grid_.edge.y(), grid_.edge.z());
    const scalar A = 2*nu*(1/sqr(h.x()) + 1/sqr(h.y()) + 1/sqr(h.z()));
    std::complex<scalar> phase[3][width_];

    for (label ix = Pstream::myProcNo(); ix < label(n[0]); ix += Pstream::nProcs())
    {
        for (label iy = 0; iy < label(n[1]); ++iy)
        {
            for (label iz = 0; iz < label(n[2]); ++iz)
            {
                if (ix == 0 && iy == 0 && iz == 0) continue;  // no mean flow
                const vector k(twoPi*ix/n[0], twoPi*iy/n[1], twoPi*iz/n[2]);
                vector cSigma;
                scalar sigma2 = 0;
                for (direction a = 0; a < 3; ++a)
                {
                    const scalar sigma = 2*std::sin(k[a]/2)/h[a];
                    sigma2 += sqr(sigma);
                    cSigma[a] = std::cos(k[a]/2)*sigma;
                }
                const scalar L = nu*sigma2;
                symmTensor P(sqr(cSigma)/(-sigma2));
                P.xx() += sqr(std::cos(k.x()/2));
                P.yy() += sqr(std::cos(k.y()/2));
                P.zz() += sqr(std::cos(k.z()/2));
                const symmTensor S(A*I - (A - L)*P);
                const symmTensor Gk(symm(tensor(inv(S)) & tensor(P)));

                for (direction a = 0; a < 3; ++a)
                {
                    for (label d = -reach_; d <= reach_; ++d)
                    {
                        phase[a][d + reach_] = std::polar(scalar(1), k[a]*d);
                    }
                }
                for (label dz = 0; dz < width_; ++dz)
                {
                    for (label dy = 0; dy < width_; ++dy)
                    {
                        const std::complex<scalar> yz = phase[1][dy]*phase[2][dz];
                        for (label dx = 0; dx < width_; ++dx)
                        {
                            green_[(dz*width_ + dy)*width_ + dx] +=
                                std::real(phase[0][dx]*yz)*Gk;
                        }
                    }
                }
            }
        }
    }
}


Foam::vector Foam::cfd3DCoupling::selfInducedVelocity::latticeConstant(scalar nu) const
{
    const scalar V = grid_.cellVolume();
    const symmTensor& G0 = green(0, 0, 0);
    return 3*constant::mathematical::pi*nu*std::cbrt(V)/V*vector(G0.xx(), G0.yy(), G0.zz());
}


Foam::scalar Foam::cfd3DCoupling::selfInducedVelocity::mobilityTimesDrag
(
    const particleCellWeights& weights, label i, const magDEM::Vec3& position,
    const vector& s, const std::vector<scalar>& bedDragOfVoxel, scalar ownBedDrag,
    scalar loneDrag, scalar liquidMassOfCell, scalar keepAbove
) const
{
    const std::array<magDEM::Index, 3>& n = grid_.count;

    // the bead's cells as offsets from the cell of its centre
    label centre[3];
    for (int a = 0; a < 3; ++a)
    {
        const long k = long(std::floor((position[a] - grid_.lo[a])/grid_.edge[a]));
        centre[a] = label(std::min<long>(std::max<long>(k, 0), n[a] - 1));
    }
    const label begin = weights.voxelBegin(i), end = weights.voxelEnd(i);
    List<labelVector> offset(end - begin);
    List<scalar> w(end - begin);
    labelVector lo(labelMax, labelMax, labelMax), hi(-labelMax, -labelMax, -labelMax);
    for (label k = begin; k < end; ++k)
    {
        const label v = weights.voxel(k);
        const label cell[3] = {v % label(n[0]), (v/label(n[0])) % label(n[1]), v/label(n[0]*n[1])};
        labelVector& r = offset[k - begin];
        for (int a = 0; a < 3; ++a)
        {
            r[a] = cell[a] - centre[a];
            if (grid_.periodic(a)) r[a] = nearestImage(r[a], n[a]);
            lo[a] = min(lo[a], r[a]);
            hi[a] = max(hi[a], r[a]);
        }
        w[k - begin] = weights.voxelWeight(k);
    }

    auto inReach = [](const labelVector& d)
    {
        return mag(d.x()) <= reach_ && mag(d.y()) <= reach_ && mag(d.z()) <= reach_;
    };
    // Phi_u = sum_a w_a G(u - r_a) s, the disturbance per unit force along s
    auto disturbance = [&](const labelVector& u, bool& complete)
    {
        vector phi(Zero);
        complete = true;
        forAll(offset, a)
        {
            const labelVector d(u - offset[a]);
            if (!inReach(d))
            {
                complete = false;
                continue;
            }
            phi += w[a]*(green(d.x(), d.y(), d.z()) & s);
        }
        return phi;
    };

    // (D27) g = s.(sum w w G).s over the bead's own cells
    scalar g = 0;
    forAll(offset, b)
    {
        bool complete;
        g += w[b]*(s & disturbance(offset[b], complete));
        if (!complete) return 2;  // beyond the table: left uncorrected
    }

    const scalar m = g/liquidMassOfCell;
    if (m*loneDrag < 1 && loneDrag/(1 - m*loneDrag) <= keepAbove)
    {
        return m*loneDrag;
    }

    // (D28) the bed drag of the other beads within one cell, weighted by
    // the square of the disturbance there
    scalar screening = 0;
    for (int a = 0; a < 3; ++a)
    {
        lo[a] -= 1;
        hi[a] += 1;
        if (grid_.periodic(a)) hi[a] = min(hi[a], lo[a] + label(n[a]) - 1);
    }
    for (label rz = lo.z(); rz <= hi.z(); ++rz)
    {
        const label cz = centre[2] + rz;
        if (cz < 0 || cz >= label(n[2])) continue;
        for (label ry = lo.y(); ry <= hi.y(); ++ry)
        {
            const label cy = (centre[1] + ry + label(n[1])) % label(n[1]);
            for (label rx = lo.x(); rx <= hi.x(); ++rx)
            {
                const label cx = (centre[0] + rx + label(n[0])) % label(n[0]);
                const labelVector u(rx, ry, rz);
                scalar own = 0;
                forAll(offset, a)
                {
                    if (offset[a] == u) own += w[a];
                }
                const scalar others =
                    bedDragOfVoxel[grid_.index(cx, cy, cz)] - own*ownBedDrag;
                if (others > 0)
                {
                    bool complete;
                    screening += others*magSqr(disturbance(u, complete));
                }
            }
        }
    }

    return m*loneDrag/(1 + m*screening/sqr(g));
}


void Foam::cfd3DCoupling::selfInducedVelocity::correct
(
    const magDEM::Particles& particles, label owned, bool distributed,
    const particleCellWeights& weights, const UList<vector>& slip,
    scalar viscosity, scalar liquidDensity, UList<scalar>& beta
)
{
    const label n = owned;
    List<scalar> loneDrag(n);
    std::vector<scalar> bedDragOfVoxel(grid_.size(), 0);
    for (label i = 0; i < n; ++i)
    {
        loneDrag[i] = loneBeadDragCoefficient(viscosity, particles.diameter[i]);
        const scalar bedDrag = max(beta[i] - loneDrag[i], scalar(0));
        for (label k = weights.voxelBegin(i); k < weights.voxelEnd(i); ++k)
        {
            bedDragOfVoxel[weights.voxel(k)] += weights.voxelWeight(k)*bedDrag;
        }
    }
    if (distributed)
    {
        // every processor's beads in the screening of (D28)
        List<scalar> total(bedDragOfVoxel.begin(), bedDragOfVoxel.end());
        Pstream::listCombineGather(total, plusEqOp<scalar>());
        Pstream::listCombineScatter(total);
        bedDragOfVoxel.assign(total.begin(), total.end());
    }

    const scalar liquidMassOfCell = liquidDensity*grid_.cellVolume();
    uncorrected_ = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar ownBedDrag = max(beta[i] - loneDrag[i], scalar(0));
        auto along = [&](const vector& s, scalar keepAbove)
        {
            return mobilityTimesDrag
            (
                weights, i, particles.position[i], s, bedDragOfVoxel, ownBedDrag,
                loneDrag[i], liquidMassOfCell, keepAbove
            );
        };
        // along the slip; without slip the mean over the three axes (each
        // screened: the mean decides)
        const scalar speed = mag(slip[i]);
        const scalar mBeta = speed > VSMALL
          ? along(slip[i]/speed, beta[i])
          : (
                along(vector(1, 0, 0), 0) + along(vector(0, 1, 0), 0)
              + along(vector(0, 0, 1), 0)
            )/3;
        if (mBeta < 1)
        {
            beta[i] = max(loneDrag[i]/(1 - mBeta), beta[i]);
        }
        else
        {
            ++uncorrected_;
        }
    }
}
