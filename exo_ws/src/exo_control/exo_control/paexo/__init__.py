"""PAEXO passive exoskeleton: shoulder angles, support tables/model, forces on the human model
(seed 003 §II-E, §IV-A/B)."""
