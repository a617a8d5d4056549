"""dgg-drake: language-driven motion planning for a 7-DOF Fetch arm in Drake.

An implementation of Park, Jia, Bansal and Manocha, "Efficient Generation of Motion Plans from
Attribute-Based Natural Language Instructions Using Dynamic Constraint Mapping" (Dynamic Grounding
Graphs and Dynamic Constraint Mapping), built as a Drake system diagram.
"""

__version__ = "0.1.0"
