"""The validation of a method against the reference: deviations with their uncertainty and an
equivalence verdict (stickslip-validation; sweeps/validation.json)."""
