/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::sphHalo::fill(List<Type>& values, const label nLocal)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(sendMap_, r)
    {
        if (sendMap_[r].size())
        {
            UOPstream os(r, pBufs);
            List<Type> sent(sendMap_[r].size());
            forAll(sendMap_[r], k)
            {
                sent[k] = values[sendMap_[r][k]];
            }
            os << sent;
            bytesSent_ += sent.size()*sizeof(Type);
        }
    }
    pBufs.finishedSends();
    forAll(recvCounts_, r)
    {
        if (recvCounts_[r])
        {
            UIPstream is(r, pBufs);
            const List<Type> received(is);
            forAll(received, k)
            {
                values[nLocal + recvStart_[r] + k] = received[k];
            }
        }
    }
}


// ************************************************************************* //
