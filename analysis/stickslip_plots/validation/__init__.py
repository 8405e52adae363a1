"""The validation of a method against the reference: deviations with their uncertainty and an
equivalence verdict (stickslip-validation; studies/validation/sweeps/validation.json)."""
