# Create or remove schema instantiations in the motor schema manager (F14).
Header header
uint8 ADD = 0                         # add instantiations (replacing any with the same id)
uint8 REMOVE = 1                      # remove the SIs named in remove_ids
uint8 REPLACE_ALL = 2                 # remove every SI, then add instantiations
uint8 action                          # ADD, REMOVE or REPLACE_ALL
SchemaInstantiation[] instantiations  # SIs to add (ADD, REPLACE_ALL)
string[] remove_ids                   # ids of the SIs to remove (REMOVE)
