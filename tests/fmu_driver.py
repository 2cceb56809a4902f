"""A small driver of the FMU through fmpy's low-level API (FMU2Slave)."""

import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class Station:
    """One instance, initialised with the given parameters."""

    def __init__(self, fmu_path, params=None, tolerance=None, start=0.0, stop=None, inputs=None, name="station"):
        self.md = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.dir = extract(fmu_path)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=False)
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
        self.set(params or {})
        self.set(inputs or {})
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = start

    def set(self, values):
        for name, value in values.items():
            ty = self.types[name]
            if ty == "Real":
                self.fmu.setReal([self.vr[name]], [float(value)])
            else:
                self.fmu.setInteger([self.vr[name]], [int(value)])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def run(self, names, t_end, h):
        rows = [[self.t, *self.get(names)]]
        n = int(round((t_end - self.t) / h))
        t0 = self.t
        for k in range(1, n + 1):
            self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=t0 + k * h - self.t)
            self.t = t0 + k * h
            rows.append([self.t, *self.get(names)])
        return np.array(rows)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)
