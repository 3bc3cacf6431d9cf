/*---------------------------------------------------------------------------*\
    fsci: fictitiousDomainFoam's stability check.

Description
    After every time step the solver checks that the step can be trusted:
    U, p and (when solved) T are finite in every cell, the linear solvers'
    initial and final residuals of this step are finite, and, when
    system/controlDict has the optional

        stabilityLimits
        {
            maxVelocity     100;    // m/s, max |U| over the cells
            maxTemperature  1000;   // K
            minTemperature  0;      // K
        }

    the fields stay within those limits (each limit optional). The fields and
    residuals are also checked for NaN after every solve (OpenFOAM cannot
    record a second NaN residual for a field within a step). A step that
    fails is not written: the last good state, the old-time value of every
    written field that keeps one (U, p, phi, T, the multipliers), is written
    as the time directory of the previous step unless that step was written
    already, with its uniform/time (time, index and deltaT of that step, so
    that a restart from it continues with the right time step and time
    index), and the solver prints the one line

        fictitiousDomainFoam: unstable at time <t>: <reason>

    (t the time name of the failed step) and exits with code 3, the contract the
    pipeline turns into "stable": false and the reason.

    OpenFOAM traps floating-point exceptions (trapFpe), which would abort a
    diverging run with a stack trace before the check sees the NaN; the
    solver turns the trap off and relies on this check instead.

\*---------------------------------------------------------------------------*/

#ifndef fictitiousDomainStabilityMonitor_H
#define fictitiousDomainStabilityMonitor_H

#include "fvCFD.H"

#include <cmath>
#include <functional>
#include <string>

namespace Foam
{

class stabilityMonitor
{
    const fvMesh& mesh_;

    scalar maxVelocity_;
    scalar maxTemperature_;
    scalar minTemperature_;

    // The time before the current step and whether it is on disk.
    scalar lastGoodTime_;
    label lastGoodTimeIndex_;
    // The time step that reached it, for its uniform/time.
    scalar lastGoodDeltaT_;
    bool lastGoodWritten_;

    std::function<void(const std::string&)> failureHook_;

    static scalar optionalLimit
    (
        const dictionary& limits,
        const word& keyword,
        const scalar unset
    )
    {
        return limits.lookupOrDefault<scalar>(keyword, unset);
    }

    template<class Type>
    static bool finite(const Type& value)
    {
        for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
        {
            if (!std::isfinite(component(value, d)))
            {
                return false;
            }
        }
        return true;
    }

    template<class Type>
    bool allFinite(const GeometricField<Type, fvPatchField, volMesh>& field)
        const
    {
        bool result = true;
        for (const Type& value : field.primitiveField())
        {
            if (!finite(value))
            {
                result = false;
                break;
            }
        }
        return returnReduce(result, andOp<bool>());
    }

    // The residuals of this step's solves of `name`, as the mesh records
    // them (solverPerformanceDict): read token by token, since a NaN is
    // written as the word nan, which the entry's own reader rejects.
    bool finiteResiduals(const word& name) const
    {
        const entry* solves =
            mesh_.solverPerformanceDict().findEntry(name, keyType::LITERAL);
        if (!solves)
        {
            return true;
        }
        ITstream& tokens = solves->stream();
        for (const token& t : tokens)
        {
            if (t.isNumber() && !std::isfinite(t.number()))
            {
                return false;
            }
            if (t.isWord())
            {
                const word& text = t.wordToken();
                if (text.find("nan") != string::npos || text.find("inf") != string::npos)
                {
                    return false;
                }
            }
        }
        return true;
    }

    // Copies of the old-time values of the written fields that keep one,
    // taken before the time is set back (which would make the fields store
    // their current, failed values as old ones).
    template<class FieldType>
    void collectOldTimes(PtrList<FieldType>& lastGood) const
    {
        const HashTable<const FieldType*> fields =
            mesh_.lookupClass<FieldType>();
        forAllConstIters(fields, iter)
        {
            const FieldType& field = *iter.val();
            if
            (
                field.writeOpt() != IOobject::AUTO_WRITE
             || field.nOldTimes() == 0
            )
            {
                continue;
            }
            lastGood.append
            (
                new FieldType
                (
                    IOobject
                    (
                        field.name(),
                        mesh_.time().timeName(),
                        mesh_,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE,
                        false
                    ),
                    field.oldTime()
                )
            );
        }
    }

public:

    stabilityMonitor(const Time& runTime, const fvMesh& mesh)
    :
        mesh_(mesh),
        maxVelocity_(GREAT),
        maxTemperature_(GREAT),
        minTemperature_(-GREAT),
        lastGoodTime_(runTime.value()),
        lastGoodTimeIndex_(runTime.timeIndex()),
        lastGoodDeltaT_(runTime.deltaTValue()),
        lastGoodWritten_(true)
    {
        const dictionary limits =
            runTime.controlDict().subOrEmptyDict("stabilityLimits");
        maxVelocity_ = optionalLimit(limits, "maxVelocity", GREAT);
        maxTemperature_ = optionalLimit(limits, "maxTemperature", GREAT);
        minTemperature_ = optionalLimit(limits, "minTemperature", -GREAT);
        if (!(maxVelocity_ > 0) || !(maxTemperature_ > minTemperature_))
        {
            FatalIOErrorInFunction(runTime.controlDict())
                << "stabilityLimits: maxVelocity must be positive and "
                << "maxTemperature above minTemperature, got maxVelocity "
                << maxVelocity_ << ", minTemperature " << minTemperature_
                << ", maxTemperature " << maxTemperature_
                << exit(FatalIOError);
        }
        if (limits.found("maxVelocity"))
        {
            Info<< "Stability limit: max |U| " << maxVelocity_ << endl;
        }
    }

    // Before ++runTime: the state of this time is the last good one.
    void startStep(const Time& runTime)
    {
        lastGoodTime_ = runTime.value();
        lastGoodTimeIndex_ = runTime.timeIndex();
        lastGoodWritten_ = isDir(runTime.timePath());
    }

    // Which field or residual is not finite; empty when all are.
    string nonFinite
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField* T
    ) const
    {
        if (!allFinite(U)) return "non-finite velocity U";
        if (!allFinite(p)) return "non-finite pressure p";
        if (T && !allFinite(*T)) return "non-finite temperature T";
        if (!returnReduce(finiteResiduals(U.name()), andOp<bool>()))
        {
            return "non-finite residual of U";
        }
        if (!returnReduce(finiteResiduals(p.name()), andOp<bool>()))
        {
            return "non-finite residual of p";
        }
        if
        (
            T
         && !returnReduce(finiteResiduals(T->name()), andOp<bool>())
        )
        {
            return "non-finite residual of T";
        }
        return string();
    }

    // Why this step cannot be trusted; empty when it can.
    string check
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField* T
    ) const
    {
        const string reason = nonFinite(U, p, T);
        if (!reason.empty())
        {
            return reason;
        }
        const scalar speed =
            maxVelocity_ < GREAT ? gMax(mag(U.primitiveField())()) : 0;
        if (speed > maxVelocity_)
        {
            return
                "max |U| " + Foam::name(speed) + " exceeds maxVelocity "
              + Foam::name(maxVelocity_);
        }
        if (T && (maxTemperature_ < GREAT || minTemperature_ > -GREAT))
        {
            const scalar hottest = gMax(T->primitiveField());
            const scalar coldest = gMin(T->primitiveField());
            if (hottest > maxTemperature_)
            {
                return
                    "max T " + Foam::name(hottest) + " exceeds maxTemperature "
                  + Foam::name(maxTemperature_);
            }
            if (coldest < minTemperature_)
            {
                return
                    "min T " + Foam::name(coldest)
                  + " is below minTemperature " + Foam::name(minTemperature_);
            }
        }
        return string();
    }

    // Called with the reason before a failed run exits (the coupled solid
    // is told why).
    void onFailure(std::function<void(const std::string&)> hook)
    {
        failureHook_ = std::move(hook);
    }

    // Keeps the last good state, reports and exits with code 3 (every rank:
    // the checks are reduced, or the caller's decision is collective).
    // `tellPartner` false: the failure came from the partner.
    void fail
    (
        Time& runTime,
        const string& reason,
        const bool tellPartner = true
    ) const
    {
        if (tellPartner && failureHook_)
        {
            failureHook_(reason);
        }
        const word failedTime = runTime.timeName();
        if (!lastGoodWritten_)
        {
            PtrList<volScalarField> scalars;
            PtrList<volVectorField> vectors;
            PtrList<surfaceScalarField> fluxes;
            collectOldTimes(scalars);
            collectOldTimes(vectors);
            collectOldTimes(fluxes);
            // Fields are written to the time directory of the current time:
            // go back one step.
            runTime.setTime(lastGoodTime_, lastGoodTimeIndex_);
            runTime.setDeltaT(lastGoodDeltaT_, false);
            for (const volScalarField& field : scalars) field.write();
            for (const volVectorField& field : vectors) field.write();
            for (const surfaceScalarField& field : fluxes) field.write();
            // What runTime.write() adds to the fields: the time's state.
            runTime.writeTimeDict();
        }
        Info<< "fictitiousDomainFoam: unstable at time " << failedTime
            << ": " << reason.c_str() << endl;
        // A non-zero UPstream::exit aborts MPI: no rank may leave before
        // every rank has written its state and the master its line (every
        // rank is here, the checks are reduced).
        returnReduce(true, andOp<bool>());
        UPstream::exit(3);
    }

    // Checked after every solve, because OpenFOAM itself cannot take a NaN
    // residual: the second solve of a field in a step reads the first one's
    // residuals back (solverPerformanceDict) and fails on the word nan.
    void stopIfNonFinite
    (
        Time& runTime,
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField* T
    ) const
    {
        const string reason = nonFinite(U, p, T);
        if (!reason.empty())
        {
            fail(runTime, reason);
        }
    }

    // After the step: finite and within the stabilityLimits; a good step's
    // time step is the one of the next step's last good state.
    void stopIfUnstable
    (
        Time& runTime,
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField* T
    )
    {
        const string reason = check(U, p, T);
        if (!reason.empty())
        {
            fail(runTime, reason);
        }
        lastGoodDeltaT_ = runTime.deltaTValue();
    }
};

} // End namespace Foam

#endif
