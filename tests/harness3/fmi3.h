/* Minimal FMI 3.0 declarations for the FMI 3 harness (written for this project from the text of
 * the FMI 3.0 standard, sections 2.2 and 3-4; not the official headers): the scalar types, the
 * status values, the callbacks and the signatures of the functions the harness calls. */
#ifndef HARNESS_FMI3_H
#define HARNESS_FMI3_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef float fmi3Float32;
typedef int32_t fmi3Int32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean;
typedef bool fmi3Clock;
typedef const char *fmi3String;
typedef uint8_t fmi3Byte;
typedef const fmi3Byte *fmi3Binary;

/* Statuses are compared as plain ints: an FMU could answer any value. */
typedef int fmi3Status;
enum { fmi3OK = 0, fmi3Warning = 1, fmi3Discard = 2, fmi3Error = 3, fmi3Fatal = 4 };

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment env, fmi3Status status,
                                       fmi3String category, fmi3String message);

typedef const char *(*fmi3GetVersionF)(void);
typedef fmi3Status (*fmi3SetDebugLoggingF)(fmi3Instance, fmi3Boolean, size_t, const fmi3String[]);
typedef fmi3Instance (*fmi3InstantiateModelExchangeF)(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                                      fmi3Boolean, fmi3InstanceEnvironment,
                                                      fmi3LogMessageCallback);
typedef fmi3Instance (*fmi3InstantiateCoSimulationF)(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                                     fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                                     const fmi3ValueReference[], size_t,
                                                     fmi3InstanceEnvironment, fmi3LogMessageCallback,
                                                     void *);
typedef fmi3Instance (*fmi3InstantiateScheduledExecutionF)(fmi3String, fmi3String, fmi3String,
                                                           fmi3Boolean, fmi3Boolean,
                                                           fmi3InstanceEnvironment,
                                                           fmi3LogMessageCallback, void *, void *,
                                                           void *);
typedef void (*fmi3FreeInstanceF)(fmi3Instance);
typedef fmi3Status (*fmi3EnterInitializationModeF)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64,
                                                   fmi3Boolean, fmi3Float64);
typedef fmi3Status (*fmi3InstanceF)(fmi3Instance); /* Exit..., EnterEventMode, Terminate, Reset, ... */
typedef fmi3Status (*fmi3GetFloat64F)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Float64[], size_t);
typedef fmi3Status (*fmi3SetFloat64F)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Float64[], size_t);
typedef fmi3Status (*fmi3GetInt32F)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Int32[], size_t);
typedef fmi3Status (*fmi3SetInt32F)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Int32[], size_t);
typedef fmi3Status (*fmi3GetInt64F)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Int64[], size_t);
typedef fmi3Status (*fmi3SetInt64F)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Int64[], size_t);
typedef fmi3Status (*fmi3GetBooleanF)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Boolean[], size_t);
typedef fmi3Status (*fmi3GetFloat32F)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Float32[], size_t);
typedef fmi3Status (*fmi3SetStringF)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3String[], size_t);
typedef fmi3Status (*fmi3GetBinaryF)(fmi3Instance, const fmi3ValueReference[], size_t, size_t[], fmi3Binary[], size_t);
typedef fmi3Status (*fmi3GetClockF)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Clock[]);
typedef fmi3Status (*fmi3FMUStatePtrF)(fmi3Instance, fmi3FMUState *); /* Get/FreeFMUState */
typedef fmi3Status (*fmi3SetFMUStateF)(fmi3Instance, fmi3FMUState);
typedef fmi3Status (*fmi3SerializedFMUStateSizeF)(fmi3Instance, fmi3FMUState, size_t *);
typedef fmi3Status (*fmi3SerializeFMUStateF)(fmi3Instance, fmi3FMUState, fmi3Byte[], size_t);
typedef fmi3Status (*fmi3DeserializeFMUStateF)(fmi3Instance, const fmi3Byte[], size_t, fmi3FMUState *);
typedef fmi3Status (*fmi3GetDirectionalDerivativeF)(fmi3Instance, const fmi3ValueReference[], size_t,
                                                    const fmi3ValueReference[], size_t,
                                                    const fmi3Float64[], size_t, fmi3Float64[], size_t);
typedef fmi3Status (*fmi3GetShiftDecimalF)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Float64[]);
typedef fmi3Status (*fmi3GetNumberOfVariableDependenciesF)(fmi3Instance, fmi3ValueReference, size_t *);
typedef fmi3Status (*fmi3UpdateDiscreteStatesF)(fmi3Instance, fmi3Boolean *, fmi3Boolean *, fmi3Boolean *,
                                                fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
typedef fmi3Status (*fmi3CompletedIntegratorStepF)(fmi3Instance, fmi3Boolean, fmi3Boolean *, fmi3Boolean *);
typedef fmi3Status (*fmi3SetTimeF)(fmi3Instance, fmi3Float64);
typedef fmi3Status (*fmi3ArrayInF)(fmi3Instance, const fmi3Float64[], size_t);  /* SetContinuousStates */
typedef fmi3Status (*fmi3ArrayOutF)(fmi3Instance, fmi3Float64[], size_t);       /* Get...States, ... */
typedef fmi3Status (*fmi3GetCountF)(fmi3Instance, size_t *);
typedef fmi3Status (*fmi3GetOutputDerivativesF)(fmi3Instance, const fmi3ValueReference[], size_t,
                                                const fmi3Int32[], fmi3Float64[], size_t);
typedef fmi3Status (*fmi3DoStepF)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *,
                                  fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
typedef fmi3Status (*fmi3ActivateModelPartitionF)(fmi3Instance, fmi3ValueReference, fmi3Float64);

#endif
