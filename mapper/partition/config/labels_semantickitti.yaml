# Label -> dynamic class table of the partition f_d (steadymap mapper, paper §IV–V).
# A label is a SemanticKITTI uint32: semantic id = label & 0xFFFF (the upper 16 bits are the instance).
# Ranges are inclusive and must not overlap. This file is the built-in default
# (steadymap::LabelTable::semantickitti()); pass another file with `partition.label_table: FILE`.
format: steadymap-label-table
version: 1
name: semantickitti
static: [[40, 99]]          # road, parking, sidewalk, building, fence, vegetation, pole, sign, ...
semi_static: [[10, 32]]     # car, bicycle, bus, motorcycle, truck, person, bicyclist, ... (movable)
dynamic: [[252, 259]]       # moving car, moving bicyclist, moving person, ...
# Ids 0 (unlabeled) and 1 (outlier) say nothing about movability. The default puts them in the
# semi-static class: only points positively labelled unmovable go into a static map (δm = {S}).
# Set to `static` to keep them in static maps, `dynamic` to drop them from S,E maps as well.
unlabelled: semi_static
# Any id not listed above (SemanticKITTI defines none; other label sets may).
other: semi_static
