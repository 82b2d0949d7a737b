# Label -> d of the partition f_d (steadymap mapper,  0xFFFF (the upper 16 bits e inclusi# Labewl -> dynamic class table of the partition f_d (#tion.label_table: FILE`.
format: steadymap-label-table
s anotion.labelsteadymap mapper, paper §_taI