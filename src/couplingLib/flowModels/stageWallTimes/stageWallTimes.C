#include "stageWallTimes.H"
#include "Ostream.H"

#include <cmath>

Foam::label Foam::stageWallTimes::add(const word& name)
{
    names_.append(name);
    seconds_.append(0);
    return names_.size() - 1;
}


Foam::scalar Foam::stageWallTimes::total() const
{
    scalar sum = 0;
    for (const scalar s : seconds_)
    {
        sum += s;
    }
    return sum;
}


void Foam::stageWallTimes::summarise(Ostream& os) const
{
    // milliseconds and hundredths of a per cent
    const auto rounded = [](scalar x, scalar unit) { return std::round(x/unit)*unit; };
    const scalar all = total();
    forAll(names_, stage)
    {
        os  << (stage ? ", " : "") << names_[stage] << ' ' << rounded(seconds_[stage], 1e-3)
            << " s (" << rounded(100*seconds_[stage]/max(all, VSMALL), 0.01) << " %)";
    }
    os  << ", total " << rounded(all, 1e-3) << " s";
}
