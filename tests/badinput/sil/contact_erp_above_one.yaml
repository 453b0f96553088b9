duration: 2
plant:
  contact_erp: 2
